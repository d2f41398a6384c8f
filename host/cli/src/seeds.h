// Seed lists on the command line, shared by `phormica simulate` and `phormica irace-export`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace phormica::cli {

// "7", "1..30", "1,5,9" and mixes ("1..3,10"): non-negative integers of at most 19 digits, a
// range at most 1 000 000 long. Throws BadInput naming the option's value when it is none of
// these.
std::vector<uint64_t> parse_seeds(const std::string& spec);

}  // namespace phormica::cli
