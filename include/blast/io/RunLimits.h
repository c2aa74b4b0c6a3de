#pragma once
// Bounds that every model file's run times are checked against on input (exit 2 with the range):
// a run that could never end, or whose records could not be written, is refused before it starts
// rather than left to run (an end time of 1e308 s or a record interval of 2e-20 s once exited 0
// after no step and one record).
namespace blast::io {

inline constexpr double kLongestEndTime = 1e6; // s of simulated time (11.6 days)
inline constexpr double kMostRecords = 1e7;    // history records per run: interval >= end_time / 1e7
inline constexpr double kMostSnapshots = 1e5;  // mesh snapshots per run: interval >= end_time / 1e5

} // namespace blast::io
