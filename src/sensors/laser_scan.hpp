// One planar laser scan, as sensor_msgs/LaserScan carries it.
#pragma once

#include <vector>

namespace formsim {

struct LaserScan {
  double angle_min = 0.0;        ///< angle of the first beam in the sensor frame, rad
  double angle_increment = 0.0;  ///< angle between consecutive beams, rad
  double range_min = 0.0;        ///< m
  double range_max = 0.0;        ///< m; a beam without return reads range_max
  std::vector<double> ranges;    ///< m, one per beam, counter-clockwise

  double angle(std::size_t i) const { return angle_min + static_cast<double>(i) * angle_increment; }
};

}  // namespace formsim
