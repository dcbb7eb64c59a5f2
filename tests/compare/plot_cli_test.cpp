// `softafford plot`: PNG files (magic bytes, > 1 kB) for real short runs and hand-written ones
// overlaid, each run's curve colour in its panels (decoded pixels), the tracking-error figure
// only when a log has the column, and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cli_runner.hpp"
#include "png_file.hpp"
#include "run_directories.hpp"

namespace fs = std::filesystem;

namespace softafford::test {
namespace {

TEST(Plot, RealRunsOverlaid) {
  if (!haveMatplotlib()) GTEST_SKIP() << "skipped: /usr/bin/python3 has no matplotlib";
  std::string error;
  const std::string a = shortPretensionRun(1, 12, error);
  ASSERT_FALSE(a.empty()) << error;
  const std::string b = shortPretensionRun(2, 12, error);
  ASSERT_FALSE(b.empty()) << error;
  const std::string out = freshDir("plots") + "/figures";
  const CliResult r = runCli({"plot", a, b, "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"loss", "max_strain", "actions", "overview"})
    EXPECT_TRUE(isPng(out + "/" + name + ".png")) << r.out;
  // No tracking_error column in these logs (unless the core logs it): then no such figure.
  const bool logged = readFile(a + "/log.csv").find("tracking_error") != std::string::npos;
  EXPECT_EQ(fs::exists(out + "/tracking_error.png"), logged) << r.out;
  // Default output directory: the first run's plots/.
  const CliResult d = runCli({"plot", a});
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_TRUE(isPng(a + "/plots/loss.png"));
}

TEST(Plot, TrackingErrorFigureWhenLogged) {
  if (!haveMatplotlib()) GTEST_SKIP() << "skipped: /usr/bin/python3 has no matplotlib";
  const std::string mpc = writtenRun("mpc", "mpc", 2e-5);
  const std::string jt = writtenRun("jt", "jacobian_transpose", std::nullopt);
  const std::string out = freshDir("plots-tracking");
  const CliResult r = runCli({"plot", mpc, jt, "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"loss", "max_strain", "tracking_error", "actions", "overview"})
    EXPECT_TRUE(isPng(out + "/" + name + ".png")) << r.out;
}

/// A log of 40 rows whose loss, strain and action norms are scaled by `scale` (two runs then
/// draw separate curves) and whose loss is zero when `no_loss` (not drawn on a log axis).
std::string scaledLog(double scale, bool no_loss) {
  std::string log = "step,t,loss,max_strain,action0_x,action0_y,action1_x,action1_y\n";
  char row[160];
  for (int k = 0; k < 40; ++k) {
    std::snprintf(row, sizeof(row), "%d,%.2f,%.6g,%.6f,%.6g,0,%.6g,0\n", k, 0.01 * k,
                  no_loss ? 0.0 : scale * 1e-5 * std::exp(-0.1 * k),
                  1.0 + scale * 0.3 * (1.0 - std::exp(-0.05 * k)),
                  scale * 2e-4 * std::exp(-0.03 * k), scale * 1e-4);
    log += row;
  }
  return log;
}

// The figures show the curves: in overview.png (2 x 2 panels: loss, max strain, actions, the
// fourth off without tracking error) each run's line colour (matplotlib's tab10 0 and 1) fills
// pixels in each of its three panels, and none in the empty one; a run whose loss is zero has
// no loss curve (and no legend entry there). Decoded by matplotlib's PNG reader.
TEST(Plot, EachRunsCurvesAreDrawnInTheirPanels) {
  if (!haveMatplotlib()) GTEST_SKIP() << "skipped: /usr/bin/python3 has no matplotlib";
  const std::string a = writtenRun("curves_a", "mpc", std::nullopt);
  const std::string b = writtenRun("curves_b", "jacobian_transpose", std::nullopt);
  writeFile(a + "/log.csv", scaledLog(1.0, false));
  writeFile(b + "/log.csv", scaledLog(0.3, false));
  const std::vector<Rgb> tab10 = {{31, 119, 180}, {255, 127, 14}};
  const std::string out = freshDir("plots-curves");
  ASSERT_EQ(runCli({"plot", a, b, "--out", out}).status, 0);
  const auto both = colourPixels(out + "/overview.png", tab10, 2, 2);
  ASSERT_EQ(both.size(), 4u);
  for (int panel = 0; panel < 4; ++panel)
    std::printf("panel %d: run a %ld px, run b %ld px\n", panel, both[panel][0], both[panel][1]);
  // Measured (1200 x 800 px, tolerance 30 per channel): run a 770, 743, 1375 px, run b 770,
  // 671, 1273 px in the loss, strain and action panels, 0 in the fourth; bound 400 (a legend
  // sample alone is a few dozen).
  for (int panel : {0, 1, 2}) {
    EXPECT_GT(both[panel][0], 400) << "panel " << panel;
    EXPECT_GT(both[panel][1], 400) << "panel " << panel;
  }
  EXPECT_EQ(both[3][0], 0);
  EXPECT_EQ(both[3][1], 0);
  // Negative control: run b with a zero loss: no orange in the loss panel (measured 0; run a
  // 811), still in the others.
  writeFile(b + "/log.csv", scaledLog(0.3, true));
  const std::string out2 = freshDir("plots-curves-noloss");
  ASSERT_EQ(runCli({"plot", a, b, "--out", out2}).status, 0);
  const auto one = colourPixels(out2 + "/overview.png", tab10, 2, 2);
  ASSERT_EQ(one.size(), 4u);
  std::printf("run b without loss: loss panel a %ld px, b %ld px\n", one[0][0], one[0][1]);
  EXPECT_GT(one[0][0], 400);
  EXPECT_EQ(one[0][1], 0);
  EXPECT_GT(one[1][1], 400);
}

TEST(PlotErrors, MissingRunPiecesAndUsage) {
  const std::string run = writtenRun("nolog", "mpc", 1e-5);
  fs::remove(run + "/log.csv");
  CliResult r = runCli({"plot", run});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(run + "/log.csv: error: expected log.csv in the run directory"),
            std::string::npos)
      << r.err;
  r = runCli({"plot", freshDir("none") + "/x"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("error: expected a run directory"), std::string::npos) << r.err;
  r = runCli({"plot"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing RUN_DIR"), std::string::npos) << r.err;
}

TEST(PlotErrors, MalformedLogIsLocated) {
  if (!haveMatplotlib()) GTEST_SKIP() << "skipped: /usr/bin/python3 has no matplotlib";
  const std::string run = writtenRun("badlog", "mpc", 1e-5);
  const std::string out = freshDir("plots-badlog");
  writeFile(run + "/log.csv", "step,t,loss,controller.note\n0,0,1e-5,fine\n1,abc,1e-6,ok\n");
  CliResult r = runCli({"plot", run, "--out", out});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(run + "/log.csv:3:1: error: column t: expected a number, got 'abc'"),
            std::string::npos)
      << r.err;
  writeFile(run + "/log.csv", "step,t\n0,0\n");
  r = runCli({"plot", run, "--out", out});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(run + "/log.csv:1:1: error: expected a column 'loss'"), std::string::npos)
      << r.err;
  // A column it does not draw may hold text (a controller's own figures).
  writeFile(run + "/log.csv", "step,t,loss,controller.note\n0,0,1e-5,fine\n1,0.01,1e-6,ok\n");
  r = runCli({"plot", run, "--out", out});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(isPng(out + "/loss.png"));
}

// Each figure's legend names a directory by its last name, however the path is written: with
// a trailing slash the label was empty for sweeps and affordance sets. A fake interpreter
// records the arguments the plot script would get.
TEST(Plot, LabelsDirectoriesWrittenWithATrailingSlash) {
  const std::string base = freshDir("labels");
  const std::string sets = base + "/affordance_55_98";
  fs::create_directories(sets);
  writeFile(sets + "/ranking.csv", "rank\n");
  writeFile(sets + "/manipulability_sets.json", "{}\n");
  const std::string run = writtenRun("labelled", "mpc", 1e-5);
  const std::string recorder = base + "/record-arguments";
  writeFile(recorder, "#!/bin/sh\nfor a in \"$@\"; do echo \"$a\"; done > \"$0.args\"\n");
  fs::permissions(recorder, fs::perms::owner_all);
  setenv("SOFTAFFORD_PYTHON", recorder.c_str(), 1);
  CliResult r = runCli({"plot", sets + "/", "--out", base + "/plots"});
  const std::string sets_args = readFile(recorder + ".args");
  r = runCli({"plot", run + "/", "--out", base + "/plots"});
  const std::string run_args = readFile(recorder + ".args");
  unsetenv("SOFTAFFORD_PYTHON");
  EXPECT_NE(sets_args.find("manipulability_sets.json\naffordance_55_98\n"), std::string::npos)
      << sets_args;
  EXPECT_NE(run_args.find("log.csv\n" + fs::path(run).filename().string() + " (mpc)\n"),
            std::string::npos)
      << run_args;
}

TEST(PlotErrors, MissingInterpreterOrMatplotlib) {
  const std::string run = writtenRun("interp", "mpc", 1e-5);
  const std::string out = freshDir("plots-none");
  setenv("SOFTAFFORD_PYTHON", "/nonexistent/python3", 1);
  CliResult r = runCli({"plot", run, "--out", out});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/python3: error: expected Debian's Python 3 with matplotlib"),
            std::string::npos)
      << r.err;
  // Python without its site-packages (-S): no matplotlib.
  const std::string wrapper = freshDir("python") + "/python-without-site";
  writeFile(wrapper, "#!/bin/sh\nexec /usr/bin/python3 -S \"$@\"\n");
  fs::permissions(wrapper, fs::perms::owner_all);
  setenv("SOFTAFFORD_PYTHON", wrapper.c_str(), 1);
  r = runCli({"plot", run, "--out", out});
  unsetenv("SOFTAFFORD_PYTHON");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("plot_runs.py: error: matplotlib is not available"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("python3-matplotlib"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out + "/loss.png"));
}

}  // namespace
}  // namespace softafford::test
