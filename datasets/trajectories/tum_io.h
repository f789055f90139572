// TUM RGB-D benchmark trajectory files (Sturm et al. 2012, groundtruth.txt): one pose per line,
// `timestamp tx ty tz qx qy qz qw` (seconds, metres, unit quaternion, T_world_sensor), '#' comments.
#pragma once

#include <string>

#include "datasets/core/status.h"
#include "datasets/core/trajectory.h"

namespace perceptbench {

/// The file text: a '# timestamp tx ty tz qx qy qz qw' header, then one line per pose with every
/// number in its shortest exact decimal form, so ParseTumTrajectory gives back the same doubles.
std::string FormatTumTrajectory(const Trajectory& trajectory);

/// Parses TUM text. Blank lines and lines starting with '#' are skipped; columns are separated by
/// spaces or tabs. InvalidInput "<where>:<line>: ..." for a wrong column count, a number that does not
/// parse or is not finite, a quaternion whose norm is not 1 within `quaternion_tolerance`, or a
/// timestamp not greater than the one before.
Result<Trajectory> ParseTumTrajectory(const std::string& text, const std::string& where,
                                      double quaternion_tolerance = 1e-3);

/// Reads / writes (atomically) a TUM trajectory file; errors name the file and line.
Result<Trajectory> ReadTumTrajectory(const std::string& path, double quaternion_tolerance = 1e-3);
Status WriteTumTrajectory(const std::string& path, const Trajectory& trajectory);

}  // namespace perceptbench
