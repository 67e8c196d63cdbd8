#include "app/option_suggest.hpp"

#include <algorithm>
#include <limits>

#include <CLI/CLI.hpp>

namespace lambert {
namespace {

std::size_t allowed_distance(std::size_t length) {
    if (length <= 4) return 1;
    if (length <= 8) return 2;
    return 3;
}

std::vector<const CLI::App*> all_subcommands(const CLI::App& app) {
    return app.get_subcommands([](const CLI::App*) { return true; });
}

// "--name" for every long name and "-n" for every short name of the app's options.
std::vector<std::string> option_spellings(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* opt : app.get_options()) {
        for (const std::string& l : opt->get_lnames()) names.push_back("--" + l);
        for (const std::string& s : opt->get_snames()) names.push_back("-" + s);
    }
    return names;
}

std::string join_or(const std::vector<std::string>& words) {
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
        out += words[i];
    }
    return out;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
    // Three rows of the dynamic-programming table: two back (for swaps), one back, this one.
    std::vector<std::size_t> prev2(b.size() + 1), prev(b.size() + 1), row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            row[j] = std::min({prev[j] + 1, row[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) row[j] = std::min(row[j], prev2[j - 2] + 1);
        }
        std::swap(prev2, prev);
        std::swap(prev, row);
    }
    return prev[b.size()];
}

std::vector<std::string> nearest_words(std::string_view word, const std::vector<std::string>& candidates) {
    std::size_t best = std::numeric_limits<std::size_t>::max();
    std::vector<std::string> nearest;
    for (const std::string& c : candidates) {
        const std::size_t d = edit_distance(word, c);
        // Too many edits for the length, or nothing kept of the shorter word ("x" for "o").
        if (d > allowed_distance(std::max(word.size(), c.size())) || d >= std::min(word.size(), c.size())) continue;
        if (d > best) continue;
        if (d < best) nearest.clear();
        best = d;
        if (std::find(nearest.begin(), nearest.end(), c) == nearest.end()) nearest.push_back(c);
    }
    if (nearest.size() > 3) nearest.resize(3);
    return nearest;
}

std::string unknown_option_hints(const CLI::App& app) {
    const CLI::App* where = &app;
    for (const CLI::App* sub : all_subcommands(app))
        if (sub->parsed()) where = sub;
    // Compared without their dashes, so that "-" and "--" are not letters in common.
    std::vector<std::string> known = option_spellings(*where), bare;
    for (const std::string& k : known) bare.push_back(k.substr(k.find_first_not_of('-')));
    std::string hints;
    for (const std::string& arg : where->remaining()) {
        if (arg.size() < 2 || arg[0] != '-') continue;
        const std::string name = arg.substr(0, arg.find('='));
        const std::size_t letters = name.find_first_not_of('-');
        if (letters == std::string::npos) continue;
        std::vector<std::string> nearest;
        for (const std::string& w : nearest_words(name.substr(letters), bare))
            nearest.push_back(known[std::size_t(std::find(bare.begin(), bare.end(), w) - bare.begin())]);
        if (nearest.empty()) continue;
        hints += "lambert: unknown option '" + name + "'; did you mean " + join_or(nearest) + "?\n";
    }
    return hints;
}

std::string subcommand_hint(const CLI::App& app, std::string_view name) {
    std::vector<std::string> names;
    for (const CLI::App* sub : all_subcommands(app)) names.push_back(sub->get_name());
    const auto nearest = nearest_words(name, names);
    return nearest.empty() ? "" : " (did you mean " + join_or(nearest) + "?)";
}

}  // namespace lambert
