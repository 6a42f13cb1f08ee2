#include "agents/skewing.h"
#include "rlinterface/format_number.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rli {

SkewingFunction SkewingFunction::identity() { return {}; }

SkewingFunction SkewingFunction::root(double k, const VariableRange& range, Normalisation normalisation) {
  if (!(k > 0.0) || !std::isfinite(k))
    throw std::invalid_argument("skewing exponent k must be > 0 (got " + format_number(k) + ")");
  if (!(range.lo < range.hi)) throw std::invalid_argument("skewing: range of '" + range.name + "' is empty");
  SkewingFunction s;
  if (k == 1.0) return s;
  s.kind_ = Kind::root;
  s.exponent_ = 1.0 / k;
  if (normalisation == Normalisation::range) {
    s.centre_ = 0.5 * (range.lo + range.hi);
    s.half_ = 0.5 * (range.hi - range.lo);
  }
  return s;
}

SkewingFunction SkewingFunction::custom(std::function<double(double)> f, std::function<double(double)> inverse) {
  if (!f) throw std::invalid_argument("skewing: a custom skewing function needs a callable");
  SkewingFunction s;
  s.kind_ = Kind::custom;
  s.f_ = std::move(f);
  s.inverse_ = std::move(inverse);
  return s;
}

double SkewingFunction::operator()(double x) const {
  switch (kind_) {
    case Kind::identity: return x;
    case Kind::root: {
      const double z = (x - centre_) / half_;
      return centre_ + half_ * std::copysign(std::pow(std::abs(z), exponent_), z);
    }
    case Kind::custom: return f_(x);
  }
  return x;
}

double SkewingFunction::inverse(double y) const {
  switch (kind_) {
    case Kind::identity: return y;
    case Kind::root: {
      const double z = (y - centre_) / half_;
      return centre_ + half_ * std::copysign(std::pow(std::abs(z), 1.0 / exponent_), z);
    }
    case Kind::custom:
      if (!inverse_) throw std::logic_error("skewing: this custom function has no inverse");
      return inverse_(y);
  }
  return y;
}

VariableRange SkewingFunction::skewed_range(const VariableRange& range) const {
  VariableRange r = range;
  r.lo = (*this)(range.lo);
  r.hi = (*this)(range.hi);
  if (!(r.lo < r.hi)) throw std::invalid_argument("skewing of '" + range.name + "' is not increasing");
  return r;
}

void Skewing::apply(std::span<const double> in, std::span<double> out, std::size_t first) const {
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = functions_[first + i](in[i]);
}

Skewing Skewing::roots(const std::vector<double>& k, const std::vector<VariableRange>& ranges,
                       SkewingFunction::Normalisation normalisation) {
  if (k.size() != ranges.size())
    throw std::invalid_argument("skewing: " + std::to_string(k.size()) + " exponents for " +
                                std::to_string(ranges.size()) + " variables (one per state variable and the action)");
  std::vector<SkewingFunction> f;
  for (std::size_t i = 0; i < k.size(); ++i) f.push_back(SkewingFunction::root(k[i], ranges[i], normalisation));
  return Skewing(std::move(f));
}

std::vector<VariableRange> Skewing::skewed_ranges(const std::vector<VariableRange>& ranges) const {
  if (ranges.size() != functions_.size()) throw std::invalid_argument("skewing: one function per variable");
  std::vector<VariableRange> out;
  for (std::size_t i = 0; i < ranges.size(); ++i) out.push_back(functions_[i].skewed_range(ranges[i]));
  return out;
}

}  // namespace rli
