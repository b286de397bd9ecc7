#include "behavior_core/field.h"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

namespace behavior_core {

using nlohmann::ordered_json;

const char* toString(FieldKind kind) {
  switch (kind) {
    case FieldKind::Boolean: return "boolean";
    case FieldKind::Integer: return "integer";
    case FieldKind::Number: return "number";
    case FieldKind::Text: return "text";
    case FieldKind::Choice: return "choice";
    case FieldKind::NodeReference: return "node reference";
    case FieldKind::FrameName: return "frame name";
    case FieldKind::NumberList: return "number list";
    case FieldKind::RecordList: return "record list";
  }
  return "unknown";
}

const char* toString(Unit unit) {
  switch (unit) {
    case Unit::None: return "";
    case Unit::Meters: return "m";
    case Unit::Degrees: return "deg";
    case Unit::Seconds: return "s";
    case Unit::MetersPerSecond: return "m/s";
    case Unit::DegreesPerSecond: return "deg/s";
    case Unit::Newtons: return "N";
    case Unit::Ratio: return "";
  }
  return "";
}

double roundForFile(double value, Unit unit) {
  double step = 1e-6;
  switch (unit) {
    case Unit::Meters:
    case Unit::Seconds:
    case Unit::MetersPerSecond: step = 1e-3; break;
    case Unit::Degrees:
    case Unit::DegreesPerSecond: step = 1e-2; break;
    case Unit::Newtons:
    case Unit::Ratio:
    case Unit::None: step = 1e-6; break;
  }
  if (!std::isfinite(value)) return value;
  double rounded = std::round(value / step) * step;
  // Print 0.1 rather than 0.10000000000000001: snap to the shortest decimal that round-trips.
  double decimals = std::round(-std::log10(step));
  double scale = std::pow(10.0, decimals);
  rounded = std::round(rounded * scale) / scale;
  return rounded == 0.0 ? 0.0 : rounded;  // no "-0.0" in files
}

namespace {

std::string describe(const ordered_json& in) {
  std::string text = in.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return std::string(in.type_name()) + " " + text;
}

std::string checkRange(double value, const FieldSpec& spec, bool integer = false) {
  auto show = [integer](double v) {
    ordered_json j = integer ? ordered_json(static_cast<std::int64_t>(v)) : ordered_json(v);
    return j.dump();
  };
  if (spec.minimum && value < *spec.minimum) return show(value) + " is below the minimum " + show(*spec.minimum);
  if (spec.maximum && value > *spec.maximum) return show(value) + " is above the maximum " + show(*spec.maximum);
  return {};
}

}  // namespace

void FieldCodec<bool>::write(const bool& value, const FieldSpec&, ordered_json& out) { out = value; }
std::string FieldCodec<bool>::read(const ordered_json& in, const FieldSpec&, bool& value) {
  if (!in.is_boolean()) return "expected true or false, got " + describe(in);
  value = in.get<bool>();
  return {};
}

void FieldCodec<int>::write(const int& value, const FieldSpec&, ordered_json& out) { out = value; }
std::string FieldCodec<int>::read(const ordered_json& in, const FieldSpec& spec, int& value) {
  if (!in.is_number_integer()) return "expected an integer, got " + describe(in);
  auto wide = in.get<std::int64_t>();
  if (wide < std::numeric_limits<int>::min() || wide > std::numeric_limits<int>::max())
    return "integer " + in.dump() + " is out of range";
  std::string range = checkRange(static_cast<double>(wide), spec, true);
  if (!range.empty()) return range;
  value = static_cast<int>(wide);
  return {};
}

void FieldCodec<double>::write(const double& value, const FieldSpec& spec, ordered_json& out) {
  out = roundForFile(value, spec.unit);
}
std::string FieldCodec<double>::read(const ordered_json& in, const FieldSpec& spec, double& value) {
  if (!in.is_number()) return "expected a number, got " + describe(in);
  double v = in.get<double>();
  if (!std::isfinite(v)) return "expected a finite number";
  std::string range = checkRange(v, spec);
  if (!range.empty()) return range;
  value = v;
  return {};
}

void FieldCodec<std::string>::write(const std::string& value, const FieldSpec&, ordered_json& out) { out = value; }
std::string FieldCodec<std::string>::read(const ordered_json& in, const FieldSpec& spec, std::string& value) {
  if (!in.is_string()) return "expected text, got " + describe(in);
  const auto& text = in.get_ref<const std::string&>();
  if (spec.kind == FieldKind::Choice) {
    bool allowed = false;
    std::string options;
    for (const auto& choice : spec.choices) {
      allowed = allowed || choice == text;
      options += (options.empty() ? "" : ", ") + choice;
    }
    if (!allowed) return "'" + text + "' is not one of: " + options;
  }
  value = text;
  return {};
}

void FieldCodec<std::vector<double>>::write(const std::vector<double>& value, const FieldSpec& spec,
                                            ordered_json& out) {
  out = ordered_json::array();
  for (double v : value) out.push_back(roundForFile(v, spec.unit));
}
std::string FieldCodec<std::vector<double>>::read(const ordered_json& in, const FieldSpec& spec,
                                                  std::vector<double>& value) {
  if (!in.is_array()) return "expected a list of numbers, got " + describe(in);
  std::vector<double> parsed;
  for (std::size_t i = 0; i < in.size(); ++i) {
    double v = 0.0;
    std::string error = FieldCodec<double>::read(in[i], spec, v);
    if (!error.empty()) return "element " + std::to_string(i) + ": " + error;
    parsed.push_back(v);
  }
  value = std::move(parsed);
  return {};
}

Field* FieldSet::find(const std::string& name) const {
  std::size_t index = indexOf(name);
  return index < fields_.size() ? fields_[index].get() : nullptr;
}

std::size_t FieldSet::indexOf(const std::string& name) const {
  std::size_t index = 0;
  while (index < fields_.size() && fields_[index]->name() != name) ++index;
  return index;
}

}  // namespace behavior_core
