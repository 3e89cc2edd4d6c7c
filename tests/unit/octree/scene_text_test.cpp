// SPDX-License-Identifier: Apache-2.0
// Scene text as oconv reads it, and the rule that commands run only when the caller says so.
#include "octree_test_util.hpp"
#include "radiance/scene.hpp"

namespace radiance {
namespace {

Status parse(const std::string& text, Scene* scene, const SceneTextOptions& options = {}) {
    auto source = memory_source(text.data(), text.size(), "test.rad");
    return read_scene_text(*source, options, scene);
}

TEST(SceneText, CorpusScene) {
    const auto bytes = test::corpus_bytes("scene.rad");
    REQUIRE_CORPUS(bytes, "scene.rad");
    Scene scene;
    ASSERT_TRUE(parse(std::string(bytes.begin(), bytes.end()), &scene).ok());
    ASSERT_EQ(scene.objects.size(), 4u);
    EXPECT_EQ(scene.objects[0].type, ObjectType::Plastic);
    EXPECT_EQ(scene.objects[0].real_args, (std::vector<double>{0.7, 0.1, 0.1, 0, 0}));
    EXPECT_EQ(scene.objects[3].name, "lamp");
    EXPECT_EQ(scene.objects[3].modifier, 1);
    EXPECT_EQ(scene.objects[3].real_args.size(), 12u);
    EXPECT_EQ(scene.objects[3].real_args[11], 3.0);
}

TEST(SceneText, AliasesNamedAndPassThrough) {
    Scene scene;
    ASSERT_TRUE(parse("void plastic grey 0 0 5 .5 .5 .5 0 0\n"
                      "grey alias grey2 grey\n"  // modifier differs from grey's: named
                      "void alias grey3 grey\n"  // same modifier as grey's (void): pass-through
                      "inherit alias grey4 grey2\n",  // inherit: pass-through
                      &scene)
                    .ok());
    ASSERT_EQ(scene.objects.size(), 4u);
    EXPECT_EQ(scene.objects[1].modifier, 0);
    EXPECT_EQ(scene.objects[1].string_args, std::vector<std::string>{"grey"});
    EXPECT_EQ(scene.objects[2].modifier, 0);
    EXPECT_TRUE(scene.objects[2].string_args.empty());
    EXPECT_EQ(scene.objects[3].modifier, 1);
    EXPECT_TRUE(scene.objects[3].string_args.empty());
}

TEST(SceneText, CommentsQuotesAndNumbers) {
    Scene scene;
    ASSERT_TRUE(parse("# a comment void plastic no 0 0 0\n"
                      "void brightfunc b 4 \"a file.cal\" 'x y' +1 -2\n0\n"
                      "3 +1.5 -.25 2e3\n"
                      "b sphere s 0 0 4 1. 0 0 1e-400\n",
                      &scene)
                    .ok());
    ASSERT_EQ(scene.objects.size(), 2u);
    EXPECT_EQ(scene.objects[0].string_args,
              (std::vector<std::string>{"a file.cal", "x y", "+1", "-2"}));
    EXPECT_EQ(scene.objects[0].real_args, (std::vector<double>{1.5, -0.25, 2000}));
    EXPECT_EQ(scene.objects[1].real_args, (std::vector<double>{1, 0, 0, 0}));
}

TEST(SceneText, ErrorsNameTheLine) {
    struct Case {
        const char* text;
        const char* message;
    };
    const Case cases[] = {
        {"void plastic a 0 0 5 1 1 1 0 0\n\nnope sphere s 0 0 4 0 0 0 1\n",
         "undefined modifier \"nope\" (line 3)"},
        {"void plastik a 0 0 0\n", "unknown type \"plastik\""},
        {"void plastic a 0 0 2 1 x\n", "bad real argument \"x\""},
        {"void plastic a x 0 0\n", "bad string argument count"},
        {"void plastic a 0 0 5 1 1\n", "unexpected end of scene"},
        {"void plastic a 0 0 1 1e999\n", "out of range"},
        {"inherit plastic a 0 0 0\n", "inappropriate use of 'inherit'"},
        {"void alias a nothing\n", "bad reference \"nothing\""},
        {"void plastic \"a\tb\" 0 0 0\n", "illegal tab in identifier"},
        {"void plastic a 1 \"open 0 0\n", "unterminated quote"},
    };
    for (const Case& c : cases) {
        Scene scene;
        const Status status = parse(c.text, &scene);
        ASSERT_FALSE(status.ok()) << c.text;
        EXPECT_NE(status.error().message.find(c.message), std::string::npos) << status.describe();
        EXPECT_EQ(status.error().source, "test.rad");
        EXPECT_GE(status.error().offset, 0);
    }
}

TEST(SceneText, IntegerArgumentsAreKept) {
    Scene scene;
    ASSERT_TRUE(parse("void plastic a 0 2 7 -3 0\n", &scene).ok());
    EXPECT_EQ(scene.objects[0].integer_args, (std::vector<int64_t>{7, -3}));
}

TEST(SceneText, CommandsAreRefusedUnlessAllowed) {
    Scene scene;
    const Status status = parse("!echo void plastic a 0 0 0\n", &scene);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().kind, ErrorKind::Unsupported);
    EXPECT_NE(status.error().message.find("not allowed"), std::string::npos);
    EXPECT_TRUE(scene.objects.empty());
}

TEST(SceneText, AllowedCommandsGoThroughTheCallersRunner) {
    std::vector<std::string> seen;
    SceneTextOptions options;
    options.run_command = [&](const std::string& command, std::vector<uint8_t>* out) {
        seen.push_back(command);
        const std::string text = "void plastic from_command 0 0 0\n";
        out->assign(text.begin(), text.end());
        return Status();
    };
    Scene scene;
    const Status status = parse(
        "void plastic first 0 0 0\r\n!gen \\\r\n  --flag\r\nfrom_command sphere s 0 0 4 0 0 0 1\n",
        &scene, options);
    ASSERT_TRUE(status.ok()) << status.describe();
    // As Radiance's fgetline gives it: carriage returns dropped, the escaped newline kept.
    EXPECT_EQ(seen, std::vector<std::string>{"gen \\\n  --flag"});
    ASSERT_EQ(scene.objects.size(), 3u);
    EXPECT_EQ(scene.objects[2].modifier, 1);
}

TEST(SceneText, EndlessCommandNestingStops) {
    SceneTextOptions options;
    options.run_command = [](const std::string&, std::vector<uint8_t>* out) {
        const std::string text = "!again\n";
        out->assign(text.begin(), text.end());
        return Status();
    };
    Scene scene;
    const Status status = parse("!again\n", &scene, options);
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.error().message.find("nested"), std::string::npos) << status.describe();
}

TEST(SceneText, ShellRunnerRunsRealCommands) {
    SceneTextOptions options;
    options.run_command = shell_command_runner();
    Scene scene;
    ASSERT_TRUE(parse("!printf 'void plastic p 0 0 3 1 2 3\\n'\n", &scene, options).ok());
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].real_args, (std::vector<double>{1, 2, 3}));
    EXPECT_FALSE(parse("!exit 3\n", &scene, options).ok());
}

TEST(SceneText, ModifierChains) {
    Scene scene;
    ASSERT_TRUE(parse("void plastic grey 0 0 5 .5 .5 .5 0 0\n"
                      "void brightfunc pat 2 f x.cal 0 0\n"
                      "pat alias grey2 grey\n"
                      "grey2 ring r 0 0 8 0 0 0 0 0 1 0 1\n",
                      &scene)
                    .ok());
    std::vector<ObjectIndex> chain;
    ASSERT_TRUE(modifier_chain(scene, 3, &chain).ok());
    // r -> grey2 (standing for grey) -> grey2's own modifier pat -> void
    EXPECT_EQ(chain, (std::vector<ObjectIndex>{2, 0, 1}));
    EXPECT_FALSE(modifier_chain(scene, 9, &chain).ok());
}

}  // namespace
}  // namespace radiance
