// The progress bar's line: the bar, the count, and the time left from the rate so far.
#include "tools/progress_bar.h"

#include <gtest/gtest.h>

namespace ingress::tools {
namespace {

TEST(ProgressBarTest, LineShowsTheCountAndTheTimeLeft) {
  EXPECT_EQ(ProgressBar::Line("walkaround", "frames", 25, 100, 10.0),
            "walkaround [#######.......................] 25/100 frames, 30 s left");
  EXPECT_EQ(ProgressBar::Line("batch", "scenes", 0, 3, 0.0),
            "batch [..............................] 0/3 scenes");
}

TEST(ProgressBarTest, FinishedLineShowsTheElapsedTime) {
  EXPECT_EQ(ProgressBar::Line("batch", "scenes", 4, 4, 125.0),
            "batch [##############################] 4/4 scenes, 2 min 5 s");
}

}  // namespace
}  // namespace ingress::tools
