#pragma once
// --analyze: print the part analysis of each file (text, or JSON Lines).

#include <string>
#include <vector>

namespace partfeed::cli {

enum class Output_format { text, json };

// Loads every file first, so that a bad file fails before anything is
// printed; returns an Exit_status.
int analyze_parts(const std::vector<std::string>& files, Output_format format, double symmetry_tolerance_degrees);

}  // namespace partfeed::cli
