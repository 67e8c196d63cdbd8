// Frame ranges and shards (farm/frame_selection.hpp, docs/farm.md): the Blender/Flamenco range
// syntax against lists written out by hand, shard chunks against the definition checked item by
// item, --shard env for Slurm job arrays and Kubernetes Indexed Jobs, and each refusal through
// the CLI: exit 2 naming the option or variable, before any device (no driver set), no file.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "farm/frame_selection.hpp"
#include "support/cli.hpp"

namespace lambert {
namespace {

namespace fs = std::filesystem;
using Frames = std::vector<uint32_t>;

TEST(FrameRange, BlenderAndFlamencoSyntax) {
    EXPECT_EQ(parse_frame_range("7", 24), (Frames{7}));
    EXPECT_EQ(parse_frame_range("0-4", 24), (Frames{0, 1, 2, 3, 4}));
    EXPECT_EQ(parse_frame_range("0-23", 24).size(), 24u);
    EXPECT_EQ(parse_frame_range("0-10:4", 24), (Frames{0, 4, 8}));
    EXPECT_EQ(parse_frame_range("0-99:4", 100).size(), 25u);  // 0, 4, ..., 96
    EXPECT_EQ(parse_frame_range("0-99:4", 100).back(), 96u);
    EXPECT_EQ(parse_frame_range("3,5,10-12", 24), (Frames{3, 5, 10, 11, 12}));
    EXPECT_EQ(parse_frame_range("10-12,3,11,5-5", 24), (Frames{3, 5, 10, 11, 12}));  // sorted, each once
    EXPECT_EQ(parse_frame_range("5-5:3", 24), (Frames{5}));
}

void expect_range_refused(const std::string& spec, uint32_t frames, const std::string& fragment) {
    try {
        parse_frame_range(spec, frames);
        FAIL() << spec << " was accepted";
    } catch (const FarmUsageError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("--frame-range"), std::string::npos) << e.what();
    }
}

TEST(FrameRange, BadSpecsAreRefusedWithTheItem) {
    expect_range_refused("", 24, "empty");
    expect_range_refused("0-24", 24, "frame 24 is past the last frame of --frames 24 (23)");
    expect_range_refused("24", 24, "past the last frame");
    expect_range_refused("5-3", 24, "'5-3': the range ends before it starts");
    expect_range_refused("0-9:0", 24, "'0-9:0': the step must be at least 1");
    expect_range_refused("3:2", 24, "a step needs a range");
    expect_range_refused("1,,2", 24, "''");
    expect_range_refused("1,", 24, "''");
    expect_range_refused("-3", 24, "not a frame F");
    expect_range_refused("1 - 3", 24, "not a frame F");
    expect_range_refused("a-b", 24, "not a frame F");
    expect_range_refused("0-99999999999", 24, "not a frame F");  // beyond 32 bits
    expect_range_refused("0-4294967295", 24, "past the last frame");
}

TEST(Shard, ParsesIndexOverCount) {
    const Shard s = parse_shard("2/5");
    EXPECT_EQ(s.index, 2u);
    EXPECT_EQ(s.count, 5u);
    for (const std::string bad : {"5/5", "0/0", "1", "1/", "/4", "-1/4", "1/4/2", "a/b", "env2"})
        EXPECT_THROW(parse_shard(bad), FarmUsageError) << bad;
}

// The definition: shards in order, the first items % count of them one item longer.
TEST(Shard, ChunksAreContiguousDisjointBalancedAndCoverEveryItem) {
    for (std::size_t items = 0; items <= 40; ++items)
        for (uint32_t count = 1; count <= 12; ++count) {
            std::size_t expected_first = 0;
            for (uint32_t i = 0; i < count; ++i) {
                const auto [first, last] = shard_bounds(items, {i, count});
                const std::size_t size = items / count + (i < items % count ? 1 : 0);
                EXPECT_EQ(first, expected_first) << items << " items, shard " << i << "/" << count;
                EXPECT_EQ(last - first, size) << items << " items, shard " << i << "/" << count;
                expected_first = last;
            }
            EXPECT_EQ(expected_first, items) << "every item in a shard: " << items << "/" << count;
        }
    const std::vector<uint32_t> frames{3, 5, 10, 11, 12, 20, 21};
    EXPECT_EQ(shard_items(frames, {0, 3}), (Frames{3, 5, 10}));
    EXPECT_EQ(shard_items(frames, {1, 3}), (Frames{11, 12}));
    EXPECT_EQ(shard_items(frames, {2, 3}), (Frames{20, 21}));
    EXPECT_TRUE(shard_items(Frames{1, 2}, {3, 4}).empty());
}

Environment env_of(const std::map<std::string, std::string>& vars) {
    return [vars](const char* name) -> const char* {
        const auto it = vars.find(name);
        return it == vars.end() ? nullptr : it->second.c_str();
    };
}

TEST(ShardEnvironment, SlurmJobArrays) {
    // sbatch --array=0-3: task 2 of 4.
    auto s = shard_from_environment(env_of({{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "0"},
                                            {"SLURM_ARRAY_TASK_MAX", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}),
                                    std::nullopt);
    EXPECT_EQ(s.shard.index, 2u);
    EXPECT_EQ(s.shard.count, 4u);
    EXPECT_NE(s.source.find("SLURM_ARRAY_TASK_ID=2"), std::string::npos) << s.source;
    // --array=1-4: the first task is shard 0.
    s = shard_from_environment(env_of({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "1"},
                                       {"SLURM_ARRAY_TASK_MAX", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}),
                               4u);
    EXPECT_EQ(s.shard.index, 0u);
    // --array=10-22:4 (10, 14, 18, 22): 18 is shard 2 of 4.
    s = shard_from_environment(env_of({{"SLURM_ARRAY_TASK_ID", "18"}, {"SLURM_ARRAY_TASK_MIN", "10"},
                                       {"SLURM_ARRAY_TASK_MAX", "22"}, {"SLURM_ARRAY_TASK_STEP", "4"},
                                       {"SLURM_ARRAY_TASK_COUNT", "4"}}),
                               std::nullopt);
    EXPECT_EQ(s.shard.index, 2u);
    EXPECT_EQ(s.shard.count, 4u);
}

TEST(ShardEnvironment, KubernetesIndexedJobs) {
    const auto s = shard_from_environment(env_of({{"JOB_COMPLETION_INDEX", "3"}}), 5u);
    EXPECT_EQ(s.shard.index, 3u);
    EXPECT_EQ(s.shard.count, 5u);
}

void expect_env_refused(const std::map<std::string, std::string>& vars, std::optional<uint32_t> count,
                        const std::string& fragment) {
    try {
        shard_from_environment(env_of(vars), count);
        FAIL() << "accepted: " << fragment;
    } catch (const FarmUsageError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(ShardEnvironment, MissingOrInconsistentVariablesAreNamed) {
    expect_env_refused({}, std::nullopt, "neither SLURM_ARRAY_TASK_ID");
    expect_env_refused({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "0"}}, std::nullopt,
                       "SLURM_ARRAY_TASK_COUNT is not set");
    expect_env_refused({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}, std::nullopt,
                       "SLURM_ARRAY_TASK_MIN is not set");
    expect_env_refused({{"SLURM_ARRAY_TASK_ID", "x1"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_COUNT", "4"}},
                       std::nullopt, "SLURM_ARRAY_TASK_ID='x1' is not a whole number");
    expect_env_refused({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_COUNT", "4"}},
                       std::nullopt, "inconsistent");
    expect_env_refused({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "4"}},
                       std::nullopt, "inconsistent");
    // --array=1,3,7: three tasks that are not a range.
    expect_env_refused({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_MAX", "7"},
                        {"SLURM_ARRAY_TASK_COUNT", "3"}},
                       std::nullopt, "SLURM_ARRAY_TASK_MAX=7");
    expect_env_refused({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}, 3u,
                       "--shard-count 3 disagrees with SLURM_ARRAY_TASK_COUNT=4");
    expect_env_refused({{"SLURM_ARRAY_TASK_ID", "1"}, {"JOB_COMPLETION_INDEX", "1"}}, 4u, "both");
    expect_env_refused({{"JOB_COMPLETION_INDEX", "1"}}, std::nullopt, "--shard-count is not");
    expect_env_refused({{"JOB_COMPLETION_INDEX", "4"}}, 4u, "JOB_COMPLETION_INDEX=4 is not below --shard-count 4");
    expect_env_refused({{"JOB_COMPLETION_INDEX", ""}}, 4u, "JOB_COMPLETION_INDEX='' is not a whole number");
}

class FarmCliRefusals : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("lambert-farm-refusals-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    // No Vulkan driver: a refusal must come before the device (which would be exit 5).
    test::CliResult run(const std::string& env, const std::string& args) {
        const std::string clean = "env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_MIN -u SLURM_ARRAY_TASK_MAX "
                                  "-u SLURM_ARRAY_TASK_COUNT -u SLURM_ARRAY_TASK_STEP -u JOB_COMPLETION_INDEX "
                                  "VK_DRIVER_FILES=/nonexistent.json";
        return test::run_lambert("render --size 8x8 --frames 24 -o '" + (dir_ / "f-{frame:04}.png").string() + "' " + args,
                                 clean + " " + env);
    }
    fs::path dir_;
};

TEST_F(FarmCliRefusals, ExitTwoNamingTheOptionOrVariable) {
    const struct {
        std::string env, args, fragment;
    } cases[] = {
        {"", "--frame-range 0-24", "--frame-range '0-24'"},
        {"", "--frame-range 4-2", "the range ends before it starts"},
        {"", "--shard 4/4", "--shard '4/4'"},
        {"", "--shard env", "neither SLURM_ARRAY_TASK_ID"},
        {"", "--shard 0/2 --shard-count 2", "--shard-count is only for --shard env"},
        {"SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_MIN=0", "--shard env", "SLURM_ARRAY_TASK_COUNT is not set"},
        {"SLURM_ARRAY_TASK_ID=9 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=4", "--shard env", "inconsistent"},
        {"JOB_COMPLETION_INDEX=2", "--shard env", "--shard-count is not"},
        {"JOB_COMPLETION_INDEX=7", "--shard env --shard-count 4", "JOB_COMPLETION_INDEX=7"},
    };
    for (const auto& c : cases) {
        const auto r = run(c.env, c.args);
        EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.output;
        EXPECT_NE(r.output.find(c.fragment), std::string::npos) << c.args << ": " << r.output;
    }
    EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(FarmCliRefusals, ASummaryInAMissingFolderIsRefusedBeforeAnyFrame) {
    const auto r = run("", "--summary " + (dir_ / "no" / "s.json").string());
    EXPECT_EQ(r.exit_code, 4) << r.output;
    EXPECT_NE(r.output.find("its folder does not exist"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace lambert
