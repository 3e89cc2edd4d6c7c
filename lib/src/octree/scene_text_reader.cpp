// SPDX-License-Identifier: Apache-2.0
// Radiance scene text: comments, inline commands and primitives, read the way oconv reads them.
#include <sys/wait.h>
#include <charconv>
#include <cstdio>
#include <memory>
#include <string>
#include <unordered_map>

#include "octree_input.hpp"
#include "radiance/byte_cursor.hpp"
#include "radiance/scene.hpp"

namespace radiance {

namespace {

constexpr const char* kVoidName = "void";
constexpr const char* kInheritName = "inherit";  // Radiance's ALIASMOD

bool is_space(int c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Radiance's isint: an optional sign and at least one digit.
bool is_integer_word(const std::string& w) {
    size_t i = (!w.empty() && (w[0] == '+' || w[0] == '-')) ? 1 : 0;
    if (i == w.size()) return false;
    for (; i < w.size(); ++i)
        if (!is_digit(w[i])) return false;
    return true;
}

// Radiance's isflt: sign, digits with an optional point (at least one digit), optional exponent.
bool is_real_word(const std::string& w) {
    size_t i = (!w.empty() && (w[0] == '+' || w[0] == '-')) ? 1 : 0;
    size_t digits = 0;
    while (i < w.size() && is_digit(w[i])) ++i, ++digits;
    if (i < w.size() && w[i] == '.') {
        ++i;
        while (i < w.size() && is_digit(w[i])) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < w.size() && (w[i] == 'e' || w[i] == 'E')) {
        ++i;
        if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
        if (i == w.size() || !is_digit(w[i])) return false;
        while (i < w.size() && is_digit(w[i])) ++i;
    }
    return i == w.size();
}

// from_chars takes neither a leading '+' nor a locale, which is what we want.
const char* skip_plus(const std::string& w) { return w.c_str() + (!w.empty() && w[0] == '+'); }

class SceneTextParser {
public:
    SceneTextParser(const ByteSource& source, const SceneTextOptions& options, Scene* scene,
                    int nesting)
        : cursor_(source, 0, detail::kOctreeWindowBytes),
          options_(options),
          scene_(scene),
          nesting_(nesting) {
        index_modifiers(0);
    }

    Status parse() {
        const size_t first_object = scene_->objects.size();
        for (;;) {
            int c = next();
            if (c < 0) break;
            if (is_space(c)) continue;
            if (c == '#') {
                while (c >= 0 && c != '\n') c = next();
            } else if (c == '!') {
                RADIANCE_TRY(run_inline_command());
            } else {
                unread_ = c;
                RADIANCE_TRY(read_primitive());
            }
        }
        RADIANCE_TRY(cursor_.status());
        if (scene_->objects.size() == first_object)
            scene_->warnings.push_back(cursor_.name() + ": empty file");
        return Status();
    }

private:
    // Make the modifiers among objects [first, end) known by name, later ones winning.
    void index_modifiers(size_t first) {
        for (size_t i = first; i < scene_->objects.size(); ++i)
            if (is_modifier(scene_->objects[i].type))
                modifiers_[scene_->objects[i].name] = static_cast<ObjectIndex>(i);
    }

    int next() {
        int c;
        if (unread_ >= 0) {
            c = unread_;
            unread_ = -1;
        } else {
            c = cursor_.next();
        }
        if (c == '\n') ++line_;
        return c;
    }
    int64_t offset() const { return cursor_.offset() - (unread_ >= 0 ? 1 : 0); }

    Status error(const std::string& message, int64_t at) const {
        return cursor_.error(ErrorKind::BadScene, message + " (line " + std::to_string(line_) + ")",
                             at);
    }

    // fgetword: skip white space; a word in single or double quotes may hold white space.
    Status word(const char* what, std::string* out, int64_t* at) {
        out->clear();
        int c = next();
        while (c >= 0 && is_space(c)) c = next();
        *at = offset() - (c >= 0 ? 1 : 0);
        if (c < 0) {
            RADIANCE_TRY(cursor_.status());
            return error(std::string("unexpected end of scene; expected ") + what, *at);
        }
        int quote = 0;
        if (c == '"' || c == '\'') {
            quote = c;
            c = next();
        }
        while (c >= 0 && (quote ? c != quote : !is_space(c))) {
            if (out->size() >= options_.max_word_bytes)
                return error(std::string(what) + " longer than " +
                                 std::to_string(options_.max_word_bytes) + " bytes",
                             *at);
            out->push_back(static_cast<char>(c));
            c = next();
        }
        if (c < 0) {
            RADIANCE_TRY(cursor_.status());
            if (quote) return error(std::string("unterminated quote in ") + what, *at);
        } else if (!quote && c == '\n') {
            --line_;  // the newline is given back, as fgetword does
            unread_ = c;
        } else if (!quote) {
            unread_ = c;
        }
        return Status();
    }

    Status count_word(const char* what, int64_t* count) {
        std::string w;
        int64_t at = 0;
        RADIANCE_TRY(word(what, &w, &at));
        int64_t value = -1;
        if (is_integer_word(w)) std::from_chars(skip_plus(w), w.c_str() + w.size(), value);
        if (value < 0) return error(std::string("bad ") + what + " \"" + w + "\"", at);
        *count = value;
        return Status();
    }

    Status read_arguments(SceneObject* object) {
        int64_t count = 0;
        std::string w;
        int64_t at = 0;
        RADIANCE_TRY(count_word("string argument count", &count));
        for (int64_t i = 0; i < count; ++i) {
            RADIANCE_TRY(word("string argument", &w, &at));
            object->string_args.push_back(w);
        }
        RADIANCE_TRY(count_word("integer argument count", &count));
        for (int64_t i = 0; i < count; ++i) {
            RADIANCE_TRY(word("integer argument", &w, &at));
            int64_t value = 0;
            const auto parsed = std::from_chars(skip_plus(w), w.c_str() + w.size(), value);
            if (!is_integer_word(w) || parsed.ec != std::errc())
                return error("bad integer argument \"" + w + "\"", at);
            object->integer_args.push_back(value);
        }
        RADIANCE_TRY(count_word("real argument count", &count));
        for (int64_t i = 0; i < count; ++i) {
            RADIANCE_TRY(word("real argument", &w, &at));
            double value = 0;
            if (!is_real_word(w)) return error("bad real argument \"" + w + "\"", at);
            const auto parsed = std::from_chars(skip_plus(w), w.c_str() + w.size(), value);
            if (parsed.ec == std::errc::result_out_of_range) {
                // Too small underflows to zero as it does in C; too large is refused.
                const size_t e = w.find_first_of("eE");
                if (e == std::string::npos || w.find('-', e) == std::string::npos)
                    return error("real argument \"" + w + "\" out of range", at);
                value = 0;
            }
            object->real_args.push_back(value);
        }
        return Status();
    }

    Status read_primitive() {
        SceneObject object;
        const auto index = static_cast<ObjectIndex>(scene_->objects.size());
        std::string modifier_name, type_name, target;
        int64_t modifier_at = 0, type_at = 0, name_at = 0, target_at = 0;
        RADIANCE_TRY(word("modifier", &modifier_name, &modifier_at));
        if (modifier_name.find('\t') != std::string::npos)
            return error("illegal tab in modifier \"" + modifier_name + "\"", modifier_at);
        RADIANCE_TRY(word("type", &type_name, &type_at));
        if (!find_object_type(type_name, &object.type))
            return error("unknown type \"" + type_name + "\"", type_at);
        RADIANCE_TRY(word("identifier", &object.name, &name_at));
        if (object.name.find('\t') != std::string::npos)
            return error("illegal tab in identifier \"" + object.name + "\"", name_at);
        const bool inherit = modifier_name == kInheritName;
        if (inherit && object.type != ObjectType::Alias)
            return error(std::string("inappropriate use of '") + kInheritName + "' modifier",
                         modifier_at);
        if (!inherit && modifier_name != kVoidName) {
            object.modifier = lookup(modifier_name);
            if (object.modifier == kVoidObject)
                return error("undefined modifier \"" + modifier_name + "\"", modifier_at);
        }
        if (object.type == ObjectType::Alias) {
            RADIANCE_TRY(word("alias target", &target, &target_at));
            const ObjectIndex aliased = lookup(target);
            if (aliased == kVoidObject) return error("bad reference \"" + target + "\"", target_at);
            // A pass-through alias simply points at its target; otherwise the target is kept by
            // name, as oconv stores it.
            if (inherit ||
                object.modifier == scene_->objects[static_cast<size_t>(aliased)].modifier)
                object.modifier = aliased;
            else object.string_args.push_back(target);
        } else {
            RADIANCE_TRY(read_arguments(&object));
        }
        scene_->objects.push_back(std::move(object));
        index_modifiers(static_cast<size_t>(index));
        return Status();
    }

    ObjectIndex lookup(const std::string& name) const {
        const auto found = modifiers_.find(name);
        return found == modifiers_.end() ? kVoidObject : found->second;
    }

    // fgetline: the rest of the line without carriage returns; a newline after a backslash
    // belongs to the command (the shell takes the pair for a continuation).
    Status run_inline_command() {
        const int64_t at = offset() - 1;
        std::string command;
        for (int c = next(); c >= 0; c = next()) {
            if (c == '\r') continue;
            if (c == '\n' && (command.empty() || command.back() != '\\')) break;
            command.push_back(static_cast<char>(c));
        }
        const size_t first_new = scene_->objects.size();
        Status status = run_scene_command(command, options_, scene_, nesting_ + 1);
        index_modifiers(first_new);
        // Problems inside the command's output name the command; others, this line.
        return status.at_offset(at).in_source(cursor_.name());
    }

public:
    static Status run_scene_command(const std::string& command, const SceneTextOptions& options,
                                    Scene* scene, int nesting);

private:
    ByteCursor cursor_;
    const SceneTextOptions& options_;
    Scene* scene_;
    int nesting_;
    int unread_ = -1;
    int64_t line_ = 1;
    std::unordered_map<std::string, ObjectIndex> modifiers_;
};

Status SceneTextParser::run_scene_command(const std::string& command,
                                          const SceneTextOptions& options, Scene* scene,
                                          int nesting) {
    const std::string name = "!" + command;
    if (!options.run_command)
        return Status::failure(ErrorKind::Unsupported,
                               "scene command \"" + command +
                                   "\" not run: running commands was not allowed by the caller");
    if (nesting > options.max_command_nesting)
        return Status::failure(ErrorKind::BadScene,
                               "scene commands nested more than " +
                                   std::to_string(options.max_command_nesting) + " deep");
    std::vector<uint8_t> output;
    RADIANCE_TRY(options.run_command(command, &output).in_source(name));
    auto source = owned_memory_source(std::move(output), name);
    return SceneTextParser(*source, options, scene, nesting).parse();
}

}  // namespace

Status read_scene_text(const ByteSource& source, const SceneTextOptions& options, Scene* scene) {
    return SceneTextParser(source, options, scene, 0).parse();
}

Status read_scene_file(const std::string& name, const SceneTextOptions& options, Scene* scene) {
    if (!name.empty() && name[0] == '!')
        return SceneTextParser::run_scene_command(name.substr(1), options, scene, 1);
    std::string path = name;
    if (!options.base_directory.empty() && !name.empty() && name[0] != '/')
        path = options.base_directory + "/" + name;
    std::unique_ptr<ByteSource> source;
    Status opened = open_file_source(path, &source);
    if (!opened.ok())
        return Status::failure(ErrorKind::Io, "cannot open scene file: " + opened.describe())
            .in_source(name);
    return read_scene_text(*source, options, scene);
}

CommandRunner shell_command_runner(size_t max_output) {
    return [max_output](const std::string& command, std::vector<uint8_t>* out) -> Status {
        FILE* pipe = popen(command.c_str(), "r");
        if (pipe == nullptr)
            return Status::failure(ErrorKind::Io, "cannot execute \"" + command + "\"");
        uint8_t buffer[1 << 15];
        size_t got = 0;
        bool too_long = false;
        while ((got = fread(buffer, 1, sizeof buffer, pipe)) > 0) {
            if (out->size() + got > max_output) {
                too_long = true;
                break;
            }
            out->insert(out->end(), buffer, buffer + got);
        }
        const int status = pclose(pipe);
        if (too_long)
            return Status::failure(ErrorKind::TooLarge, "output of \"" + command + "\" exceeds " +
                                                            std::to_string(max_output) + " bytes");
        if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
            return Status::failure(ErrorKind::Io, "command \"" + command + "\" failed");
        return Status();
    };
}

}  // namespace radiance
