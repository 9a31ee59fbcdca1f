// Plots through gnuplot: strings from experiment files (group, variant and scene names) reach
// the script only inside gnuplot strings, so none can end one and run a command.
#include "foresight/io/plot.h"

#include <gtest/gtest.h>

#include "test_paths.h"

namespace foresight {
namespace {

TEST(Plot, ALabelCannotBreakOutOfItsStringAndRunACommand) {
  test::TempDir tmp;
  const auto pwned = tmp.path() / "pwned";
  // A newline ended the quoted title and started a gnuplot command; `system` runs a shell.
  const std::string evil = "group'\nsystem('touch " + pwned.string() + "')\nset title 'x";
  PlotSeries s;
  s.label = evil;
  s.x = {0, 1, 2};
  s.y = {0.1, 0.5, 0.7};
  PlotPanel p{evil, "time [s]", "coverage\r\n" + evil, {s}, 0.0, 1.0, {}};
  writePlotPng(tmp.path() / "plot.png", {p}, 1, 320, 240);
  EXPECT_TRUE(std::filesystem::exists(tmp.path() / "plot.png"));
  EXPECT_FALSE(std::filesystem::exists(pwned)) << "the label ran a command";
}

}  // namespace
}  // namespace foresight
