// Unlabelled markers (QTM's 3DNoLabels) to the pipeline's markers: nearest neighbour with a
// gate, each measured marker used at most once.
//
// `expected` holds where each pipeline marker is expected (tissue frame, m: its last
// associated position, the rest position before the first), `measured` the unlabelled markers
// of one frame in the same frame and units. Every (pipeline marker, measured marker) pair
// closer than `gate` is a candidate; candidates are taken in order of increasing distance,
// skipping a pair when either side is already taken (greedy: optimal whenever the markers are
// more than 2 * gate apart, the intended use). Compared in the first `dimension` coordinates
// (2: the tissue plane; 3: space).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace softafford::qualisys {

/// For each expected marker the index into `measured` associated with it, or -1 when no
/// measured marker lies within `gate` (occluded, or moved further than the gate in a frame).
std::vector<int> associateMarkers(const std::vector<Eigen::Vector3d>& expected,
                                  const std::vector<Eigen::Vector3d>& measured, double gate,
                                  int dimension);

}  // namespace softafford::qualisys
