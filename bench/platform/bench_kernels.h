// In-process kernel figures of the platform benchmark (no SystemC): the SAD
// block match, the SFAST check, a reader. Each is timed by this process's
// CPU time, best of a few repetitions.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace edflow::bench {

// The 3-scale block match of one flow vector (blocks 25/13/7, radius 3:
// 41307 SADs) on patches with `density` of the pixels non-zero.
nlohmann::json sad_block_match(double density, int repeats);
// SfastAsBuilt::process per event over a recording's events.
nlohmann::json sfast_check(const std::string& recording);
// A reader's events per second over a whole file (from the page cache).
nlohmann::json reader_speed(const std::string& file);

}  // namespace edflow::bench
