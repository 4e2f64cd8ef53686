#pragma once
// The simulated robot as an LCM node (plant_node.cpp), and PLANT_RESET from outside.
#include <string>
#include <vector>

namespace swimbench::bench {

struct PlantNodeOptions {
  std::string can, config, lcm_url, calib_out;
  double seconds = 0;
};

int run_plant(const PlantNodeOptions& o);
int run_reset(const std::vector<double>& pose, const std::string& lcm_url);

}  // namespace swimbench::bench
