// The log stage: log.csv's header and one row per step; controller_status.csv only for a
// controller that reports a status; nothing at all with output.log false.
#include "log_stage.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>

#include "cli_runner.hpp"

namespace softafford::core {
namespace {

LogRow row(int step) {
  LogRow r;
  r.step = step;
  r.t = 0.01 * step;
  r.loss = 1.25e-7;
  r.kappa = Vector::Constant(1, 0.0123456789012);
  r.markers = Vector::Constant(2, 0.05);
  r.valid = {false};
  r.action = Vector::Constant(2, -2e-4);
  r.max_strain = step == 0 ? std::nullopt : std::optional<double>(1.0625);
  r.tracking_error = step == 0 ? std::nullopt : std::optional<double>(3.5e-6);
  r.controller_metrics = {step == 0 ? NAN : 12.0, 0.25};
  return r;
}

std::vector<std::string> lines(const std::string& path) {
  std::vector<std::string> out;
  std::istringstream in(test::readFile(path));
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

constexpr const char* kHeader =
    "step,t,loss,kappa,m_x,m_y,m_valid,a_x,a_y,max_strain,tracking_error,controller.iterations,"
    "controller.solve_ms,time_sense_ms";

TEST(LogStage, WritesTheHeaderAndARowPerStepWithTheStageTimes) {
  const std::string dir = test::freshDir("logstage");
  StageTimings timings({"sense", "log"});
  timings.record(0, 0.5);
  {
    LogStage log(true, dir, kHeader);
    log.write(row(0), timings, 1, "");
    log.write(row(1), timings, 1, "");
    log.flush();
    const auto l = lines(dir + "/log.csv");
    ASSERT_EQ(l.size(), 3u);
    EXPECT_EQ(l[0], kHeader);
    // 9 significant digits; an unknown strain, a missing prediction and a NaN metric are
    // empty cells.
    EXPECT_EQ(l[1], "0,0,1.25e-07,0.0123456789,0.05,0.05,0,-0.0002,-0.0002,,,,0.25,0.5");
    EXPECT_EQ(
        l[2],
        "1,0.01,1.25e-07,0.0123456789,0.05,0.05,0,-0.0002,-0.0002,1.0625,3.5e-06,12,0.25,0.5");
  }
  // No controller status: no status file.
  EXPECT_FALSE(std::filesystem::exists(dir + "/controller_status.csv"));
}

TEST(LogStage, AControllerStatusGoesToItsOwnFileQuotedAndLogCsvIsUnchanged) {
  const std::string plain = test::freshDir("logplain"), with = test::freshDir("logstatus");
  StageTimings timings({"log"});
  {
    LogStage a(true, plain, "header");
    LogStage b(true, with, "header");
    for (int step = 0; step < 3; ++step) {
      a.write(row(step), timings, 0, "");
      // A status from step 1 on, with a comma and a quote.
      b.write(row(step), timings, 0, step == 0 ? "" : "vjp 31 it, \"clipped\"");
    }
  }  // destroyed: flushed
  EXPECT_EQ(test::readFile(with + "/log.csv"), test::readFile(plain + "/log.csv"));
  const auto l = lines(with + "/controller_status.csv");
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0], "step,t,status");
  EXPECT_EQ(l[1], "1,0.01,\"vjp 31 it, \"\"clipped\"\"\"");
  EXPECT_EQ(l[2], "2,0.02,\"vjp 31 it, \"\"clipped\"\"\"");
}

TEST(LogStage, OutputLogFalseWritesNothing) {
  const std::string dir = test::freshDir("lognone");
  {
    LogStage log(false, dir, "header");
    log.write(row(0), StageTimings({"log"}), 0, "status");
    log.flush();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(LogStage, CsvFieldQuotesAndFlattensLineBreaks) {
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\"\nbye"), "\"say \"\"hi\"\" bye\"");
}

}  // namespace
}  // namespace softafford::core
