// A sweep as a labelled PCD file. A file of its own: only its callers (the episode, `vantage
// scan`) then load PCL's I/O library, not every program that sweeps the laser.

#include "sim/laser/laser.h"

#include "planner/perception/pcd_io.h"

namespace vantage::sim {

void WriteSweepPcd(const std::filesystem::path& path, const SweepResult& sweep) {
  planner::WriteLabeledPcd(path, sweep.scan, sweep.hit_body_id);
}

}  // namespace vantage::sim
