#include "cli_util.h"

#include <cmath>
#include <cstdlib>
#include <vector>

namespace nusselt::cli {
namespace {

std::vector<double> parse_list(const std::string& text, const char* what, size_t n) {
  std::vector<double> v;
  const char* p = text.c_str();
  while (*p) {
    while (*p == ' ' || *p == ',') ++p;
    if (!*p) break;
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    if (end == p) throw UsageError(std::string(what) + ": cannot parse '" + text + "'");
    if (!std::isfinite(x)) throw UsageError(std::string(what) + ": value is NaN or infinite");
    v.push_back(x);
    p = end;
  }
  if (v.size() != n)
    throw UsageError(std::string(what) + ": expected " + std::to_string(n) +
                     " comma-separated numbers, got '" + text + "'");
  return v;
}

} // namespace

std::array<double, 3> parse_triple(const std::string& text, const char* what) {
  const auto v = parse_list(text, what, 3);
  return {v[0], v[1], v[2]};
}

std::array<double, 4> parse_quad(const std::string& text, const char* what) {
  const auto v = parse_list(text, what, 4);
  return {v[0], v[1], v[2], v[3]};
}

} // namespace nusselt::cli
