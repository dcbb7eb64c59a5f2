// The fake bench of a hardware pipeline file (configs/hardware/*.yaml): one fake UR controller
// per `actuators` entry with its TCP at the contact's rest position in that arm's base frame, a
// fake QTM server with the file's labels, and the phantom (bench_tissue.hpp) between them, all
// built from the file's own transforms. The pipeline's model grid is the authors' numbering
// (node = row * 11 + col, `spacing` apart), which gives the rest positions.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bench_tissue.hpp"

namespace softafford::fakes {

class BenchRig {
 public:
  /// `config`: the pipeline file; `tissue_yaml`: the phantom's sim_tissue section (a file).
  BenchRig(const std::string& config, const std::string& tissue_yaml);
  ~BenchRig();

  /// `--set` overrides that point the pipeline at the fakes (host and ports).
  std::vector<std::string> loopbackOverrides() const;
  int dimension() const { return dimension_; }
  /// Rest positions (tissue frame, m): of node `n`, and of the file's markers, stacked.
  Vector nodePosition(int n) const;
  Vector markerRest() const { return marker_rest_; }

  /// The fake arms' clock (their programs' watchdog): stands still unless a test moves it.
  ManualClock arm_clock;
  std::vector<std::unique_ptr<FakeUrController>> arms;
  std::unique_ptr<FakeQtm> qtm;
  std::unique_ptr<BenchTissue> tissue;

 private:
  int dimension_ = 3;
  double spacing_ = 0.0;
  Vector marker_rest_;
};

}  // namespace softafford::fakes
