#pragma once
/// \file
/// Writing and reading an approximator's learned parameters (weights or
/// cases) as text, exactly: doubles in hexadecimal floating point, so a
/// saved agent reloads bit for bit. Each block starts with a tag and its
/// sizes; a short or malformed block throws std::runtime_error.

#include <cstddef>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

/// The text format of saved agents (learned_state.h): blocks of a tag, sizes
/// and values in hexadecimal floating point.
namespace rli::learned_state {

/// Writes v in hexadecimal floating point, 8 values per line.
inline void write_values(std::ostream& out, const std::vector<double>& v) {
  const auto flags = out.flags();
  out << std::hexfloat;
  for (std::size_t i = 0; i < v.size(); ++i) out << v[i] << ((i % 8 == 7 || i + 1 == v.size()) ? '\n' : ' ');
  out.flags(flags);
}

/// Reads n values as write_values wrote them; throws std::runtime_error naming
/// `what` when the input ends early or a value is malformed.
inline std::vector<double> read_values(std::istream& in, std::size_t n, const std::string& what) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::string token;
    if (!(in >> token)) throw std::runtime_error("agent file: " + what + " ends after " + std::to_string(i) + " of " +
                                                 std::to_string(n) + " values (truncated?)");
    std::size_t used = 0;
    try {
      v[i] = std::stod(token, &used);  // accepts hexadecimal floating point
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != token.size())
      throw std::runtime_error("agent file: " + what + " has a malformed value '" + token + "'");
  }
  return v;
}

/// "tag n1 n2 ..." : checks the tag and reads the sizes.
inline std::vector<std::size_t> read_header(std::istream& in, const std::string& tag, std::size_t sizes) {
  std::string t;
  if (!(in >> t) || t != tag)
    throw std::runtime_error("agent file: expected a '" + tag + "' block, found '" + t + "'");
  std::vector<std::size_t> n(sizes);
  for (auto& x : n)
    if (!(in >> x)) throw std::runtime_error("agent file: malformed '" + tag + "' header");
  return n;
}

}  // namespace rli::learned_state
