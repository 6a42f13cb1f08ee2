#include "experiments/lib/text.h"

#include <cmath>
#include <exception>
#include <sstream>

namespace rli::text {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, separator)) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    out.push_back(b == std::string::npos ? std::string() : item.substr(b, e - b + 1));
  }
  return out;
}

std::optional<long long> parse_integer(const std::string& text, long long lo, long long hi) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || v < lo || v > hi) return std::nullopt;
  return v;
}

std::optional<double> parse_number(const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool parse_number_list(const std::string& text, std::vector<double>& out, std::string& bad_item) {
  out.clear();
  for (const std::string& item : split(text, ',')) {
    const auto v = parse_number(item);
    if (!v) {
      bad_item = item;
      return false;
    }
    out.push_back(*v);
  }
  return true;
}

}  // namespace rli::text
