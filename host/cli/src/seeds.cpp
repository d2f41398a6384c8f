#include "seeds.h"

#include <fmt/format.h>

#include <sstream>

#include "commands.h"

namespace phormica::cli {
namespace {

uint64_t parse_seed(const std::string& text, const std::string& whole) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
      text.size() > 19) {
    throw BadInput(
        fmt::format("--seeds {}: expected N, A..B or a comma-separated list of "
                    "non-negative integers",
                    whole));
  }
  return std::stoull(text);
}

}  // namespace

std::vector<uint64_t> parse_seeds(const std::string& spec) {
  std::vector<uint64_t> seeds;
  std::stringstream in(spec);
  std::string part;
  while (std::getline(in, part, ',')) {
    size_t dots = part.find("..");
    if (dots == std::string::npos) {
      seeds.push_back(parse_seed(part, spec));
      continue;
    }
    uint64_t a = parse_seed(part.substr(0, dots), spec),
             b = parse_seed(part.substr(dots + 2), spec);
    if (b < a || b - a >= 1000000) throw BadInput(fmt::format("--seeds {}: bad range", spec));
    for (uint64_t s = a; s <= b; ++s) seeds.push_back(s);
  }
  if (seeds.empty()) throw BadInput("--seeds: no seed given");
  return seeds;
}

}  // namespace phormica::cli
