#pragma once
/// @file
/// Parameter structs read from and written to YAML through one table of named fields: each row
/// binds a name to a member (or to a member of a section struct) and says how a YAML node becomes
/// its value. The perception and decision parameters use it; each keeps its own value rules
/// (ranges, finiteness, list lengths) and its own messages; DecodeInRange is the range-checked
/// number most rows use.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace vantage::common {

/// One row: how a node is read into `Params` (throwing with the reason, without the field's
/// name, which the caller adds) and how the value is written back.
template <typename Params>
struct YamlField {
  std::function<void(Params&, const YAML::Node&)> read;
  std::function<void(const Params&, YAML::Emitter&)> write;
};

/// The rows by name, in the order ToYaml writes them.
template <typename Params>
using YamlFields = std::map<std::string, YamlField<Params>>;

/// A row for `member`, whose value `decode(node)` makes (or throws).
template <typename Params, typename T, typename Decode>
YamlField<Params> BindYamlField(T Params::*member, Decode decode) {
  return {[member, decode](Params& p, const YAML::Node& node) { p.*member = decode(node); },
          [member](const Params& p, YAML::Emitter& out) { out << p.*member; }};
}

/// A row for `member` of the section struct `section`, whose value `decode(node)` makes.
template <typename Params, typename Section, typename T, typename Decode>
YamlField<Params> BindYamlField(Section Params::*section, T Section::*member, Decode decode) {
  return {[section, member, decode](Params& p, const YAML::Node& node) {
            (p.*section).*member = decode(node);
          },
          [section, member](const Params& p, YAML::Emitter& out) { out << (p.*section).*member; }};
}

/// "[lo, hi]", or "(lo, hi]" when `lo_open`.
inline std::string RangeText(double lo, bool lo_open, double hi) {
  std::ostringstream s;
  s << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
  return s.str();
}

/// The number a scalar `node` holds, finite and in [lo, hi] (lo excluded when `lo_open`).
/// @throws std::invalid_argument "not a number" (or "not an integer" for an integral T), or
///         "must be finite and lie in [lo, hi]", without the field's name.
template <typename T>
T DecodeInRange(const YAML::Node& node, double lo, bool lo_open, double hi) {
  T value{};
  if (!node.IsScalar() || !YAML::convert<T>::decode(node, value)) {
    throw std::invalid_argument(std::is_floating_point_v<T> ? "not a number" : "not an integer");
  }
  const double v = static_cast<double>(value);
  if (!std::isfinite(v) || v < lo || (lo_open && v == lo) || v > hi) {
    throw std::invalid_argument("must be finite and lie in " + RangeText(lo, lo_open, hi));
  }
  return value;
}

/// A row for `member`, a number read by DecodeInRange<T>(node, lo, lo_open, hi).
template <typename Params, typename T>
YamlField<Params> BindRangeField(T Params::*member, double lo, bool lo_open, double hi) {
  return BindYamlField(member, [lo, lo_open, hi](const YAML::Node& node) {
    return DecodeInRange<T>(node, lo, lo_open, hi);
  });
}

/// Writes every row of `fields` as a key and its value, in the table's order.
template <typename Params>
void EmitYamlFields(const YamlFields<Params>& fields, const Params& params, YAML::Emitter& out) {
  for (const auto& [name, field] : fields) {
    out << YAML::Key << name << YAML::Value;
    field.write(params, out);
  }
}

}  // namespace vantage::common
