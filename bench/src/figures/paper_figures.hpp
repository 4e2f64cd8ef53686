#pragma once
// PNG figures in the spirit of the paper's: efficiency bars (Fig. 5), curvature fields side by
// side (Fig. 6), snapshots with the drag or momentum on each segment (Fig. 7), and the local
// connection over (s, t) (Fig. 3).
#include <string>
#include <vector>

#include "swimbench/optimizer/gait_file.hpp"

namespace swimbench::bench {

struct Bar {
  std::string label;
  double value;  // normalised efficiency
  double raw;
};

void efficiency_bars(const std::string& path, const std::vector<std::string>& panel_titles,
                     const std::vector<std::vector<Bar>>& panels);
void curvature_fields(const std::string& path, const std::vector<std::string>& titles,
                      const std::vector<optimizer::GaitFile>& files);
void swimmer_snapshots(const std::string& path, const std::vector<std::string>& titles,
                       const std::vector<optimizer::GaitFile>& files, int segments);
void connection_field_map(const std::string& path, const std::string& title,
                          const optimizer::GaitFile& file, int segments);

}  // namespace swimbench::bench
