// The typo suggestions of lambert's command line (src/app/option_suggest.hpp): the distance, and
// which candidates are near enough to offer.
#include "app/option_suggest.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace lambert {
namespace {

TEST(OptionSuggest, EditDistanceCountsInsertionsDeletionsSubstitutionsAndSwaps) {
    EXPECT_EQ(edit_distance("", ""), 0u);
    EXPECT_EQ(edit_distance("", "abc"), 3u);
    EXPECT_EQ(edit_distance("abc", ""), 3u);
    EXPECT_EQ(edit_distance("size", "size"), 0u);
    EXPECT_EQ(edit_distance("sise", "size"), 1u);      // substitution
    EXPECT_EQ(edit_distance("frmaes", "frames"), 1u);  // one swap of neighbours
    EXPECT_EQ(edit_distance("szie", "size"), 1u);
    EXPECT_EQ(edit_distance("fram", "frames"), 2u);    // insertions
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
    EXPECT_EQ(edit_distance("ca", "abc"), 3u);         // optimal string alignment, not Damerau's 2
}

TEST(OptionSuggest, OnlyCandidatesNearEnoughForTheirLengthAreOffered) {
    const std::vector<std::string> options{"size", "frames", "fov", "view", "camera-position", "camera-target", "o"};
    EXPECT_EQ(nearest_words("sise", options), std::vector<std::string>{"size"});
    EXPECT_EQ(nearest_words("veiw", options), std::vector<std::string>{"view"});
    EXPECT_EQ(nearest_words("camra-position", options), std::vector<std::string>{"camera-position"});
    EXPECT_EQ(nearest_words("frams", options), std::vector<std::string>{"frames"});
    EXPECT_TRUE(nearest_words("vixx", options).empty());  // two edits in four letters
    EXPECT_TRUE(nearest_words("x", options).empty());     // nothing kept of "o"
    EXPECT_TRUE(nearest_words("qqqqqqqq", options).empty());
    EXPECT_TRUE(nearest_words("camera-tilt", options).empty());  // four edits from camera-target
}

TEST(OptionSuggest, TiesAreAllOfferedInOrderAndAtMostThree) {
    EXPECT_EQ(nearest_words("fox", {"fov", "foo", "fog", "fob", "box"}),
              (std::vector<std::string>{"fov", "foo", "fog"}));
    EXPECT_EQ(nearest_words("sizes", {"size", "sizes"}), std::vector<std::string>{"sizes"});
}

}  // namespace
}  // namespace lambert
