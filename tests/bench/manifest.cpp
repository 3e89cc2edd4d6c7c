// SPDX-License-Identifier: Apache-2.0
#include "manifest.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

namespace bench {

bool Manifest::wants(const std::string& peer) const {
    return peers.empty() || std::find(peers.begin(), peers.end(), peer) != peers.end();
}

std::string read_manifest(const std::string& path, Manifest* out) {
    std::ifstream file(path);
    if (!file) return path + ": cannot be read";
    try {
        const nlohmann::json j = nlohmann::json::parse(file);
        out->work = j.at("work").get<std::string>();
        out->results = j.at("results").get<std::string>();
        out->checks = j.value("checks", true);
        out->threads = j.value("threads", std::vector<int>{1, 2});
        out->peers = j.value("peers", std::vector<std::string>{});
        for (const auto& t : j.value("tasks", nlohmann::json::array()))
            out->tasks.push_back({t.at("task").get<std::string>(), t.at("from").get<std::string>(),
                                  t.at("to").get<std::string>()});
        for (const auto& i : j.value("inputs", nlohmann::json::array())) {
            Input input;
            input.name = i.at("name").get<std::string>();
            input.picture = i.at("picture").get<std::string>();
            input.exact = i.at("exact").get<std::string>();
            input.width = i.at("width").get<int>();
            input.height = i.at("height").get<int>();
            input.openexr = i.value("openexr", false);
            input.limit = i.value("limit", false);
            const nlohmann::json processes = i.value("processes", nlohmann::json::object());
            for (const auto& [key, p] : processes.items())
                input.processes[key] = {p.value("decoded", ""), p.value("encoded", "")};
            if (input.name.empty() || input.name.find('/') != std::string::npos)
                return path + ": input name \"" + input.name + "\" is empty or holds a '/'";
            out->inputs.push_back(std::move(input));
        }
        for (const auto& l : j.value("layers", nlohmann::json::array())) {
            Layer layer;
            layer.name = l.at("name").get<std::string>();
            layer.kind = l.at("kind").get<std::string>();
            layer.file = l.at("file").get<std::string>();
            layer.exact = l.at("exact").get<std::string>();
            layer.width = l.at("width").get<int>();
            layer.height = l.at("height").get<int>();
            layer.reference_depth = l.value("reference_depth", "");
            const nlohmann::json processes = l.value("processes", nlohmann::json::object());
            for (const auto& [key, p] : processes.items())
                layer.processes[key] = {p.value("decoded", ""), p.value("encoded", "")};
            if (layer.name.empty() || layer.name.find('/') != std::string::npos)
                return path + ": layer name \"" + layer.name + "\" is empty or holds a '/'";
            if (layer.kind != "depth" && layer.kind != "normal")
                return path + ": layer " + layer.name + " is of unknown kind \"" + layer.kind +
                       "\"";
            out->layers.push_back(std::move(layer));
        }
    } catch (const nlohmann::json::exception& e) {
        return path + ": " + e.what();
    }
    return "";
}

}  // namespace bench
