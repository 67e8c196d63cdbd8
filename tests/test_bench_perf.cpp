// `lambert bench perf --quick` through the real binary at a tiny size with the validation layer
// on: it must run cleanly and write perf.csv and perf.md whose numbers are finite, with the
// image-size rows and the goal rows (each met, not met, or not measured). Times are never
// asserted (benchmarks are programs, not tests).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// Splits one CSV line (quoted cells may hold commas).
std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (char c : line) {
        if (c == '"') quoted = !quoted;
        else if (c == ',' && !quoted) out.emplace_back();
        else out.back() += c;
    }
    return out;
}

TEST(BenchPerf, QuickRunWritesFiniteResults) {
    const fs::path dir = fs::temp_directory_path() / ("lambert-bench-perf-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const std::string cmd = std::string("cd ") + LAMBERT_SOURCE_DIR + " && " + LAMBERT_BINARY +
                            " bench perf --quick --size 32x18 --validation --out " + dir.string() + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::string output;
    char buf[4096];
    for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
    const int status = pclose(p);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
    EXPECT_NE(output.find("validation layer on"), std::string::npos) << output;
    EXPECT_EQ(output.find("lambert: validation"), std::string::npos) << output;

    ASSERT_TRUE(fs::exists(dir / "perf.md")) << output;
    std::ifstream csv(dir / "perf.csv");
    ASSERT_TRUE(csv) << output;
    std::string line;
    ASSERT_TRUE(std::getline(csv, line));
    EXPECT_EQ(line, "group,case,value,unit,baseline,baseline_value,ratio,note");
    int rows = 0;
    bool groups[7] = {false, false, false, false, false, false, false};  // frame, overhead, capture, load, term, size, goal
    int goals = 0, sizes = 0;
    while (std::getline(csv, line)) {
        const std::vector<std::string> c = cells(line);
        ASSERT_EQ(c.size(), 8u) << line;
        const double value = std::strtod(c[2].c_str(), nullptr);
        EXPECT_TRUE(std::isfinite(value) && value >= 0.0) << line;
        if (!c[6].empty()) {
            EXPECT_TRUE(std::isfinite(std::strtod(c[6].c_str(), nullptr))) << line;
        }
        const char* names[7] = {"frame", "overhead", "capture", "load", "term", "size", "goal"};
        for (int k = 0; k < 7; ++k) groups[k] = groups[k] || c[0] == names[k];
        if (c[0] == "size") ++sizes;
        if (c[0] == "goal") {
            ++goals;  // each says met, not met, or not measured and why
            EXPECT_TRUE(c[7].find(": met") != std::string::npos || c[7].find(": not met") != std::string::npos ||
                        c[7].find(": not measured: ") != std::string::npos)
                << line;
        }
        ++rows;
    }
    EXPECT_GE(rows, 8) << output;
    EXPECT_EQ(sizes, 8) << output;  // two sizes x frame, readback, encode, floor
    // the bunny / glmark2 (not measured: --quick runs no peer), capture / CPU bound, capture /
    // render-only, one-shot / f3d, first frame / floor, and the prep rows' ns per triangle (its
    // memory and bunny goals need sizes and files --quick skips)
    EXPECT_EQ(goals, 6) << output;
    for (bool g : groups) EXPECT_TRUE(g) << output;
    fs::remove_all(dir);
}

}  // namespace
