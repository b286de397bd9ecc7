#pragma once
// A node type declares each of its fields once, bound to a member of its definition. That one
// declaration drives JSON I/O, validation, sync payloads, generic UI editors and mirroring.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace behavior_core {

enum class FieldKind {
  Boolean,
  Integer,
  Number,
  Text,
  Choice,         // text restricted to FieldSpec::choices
  NodeReference,  // the name of another node in the tree
  FrameName,      // a tf2 frame id
  NumberList,
  RecordList,  // a list of records with declared columns (FieldSpec::columns), e.g. footsteps
};

// What mirroring left and right does to a field (behavior_core/mirror.h). Default: names, node
// references and frame names swap left/right, everything else is kept.
enum class MirrorRule {
  Default,
  Keep,
  SwapSides,   // text: left <-> right, Left <-> Right, LEFT <-> RIGHT
  Negate,      // numbers and number lists: a y coordinate, a roll or yaw angle
  JointTable,  // number list of joint angles: signs from the robot's mirror table group (mirror_group)
  Pose,        // number list [x, y, z, rollDeg, pitchDeg, yawDeg]: reflected across the x-z plane
};

// Units decide rounding in files and the editor shown to the operator.
enum class Unit { None, Meters, Degrees, Seconds, MetersPerSecond, DegreesPerSecond, Newtons, Ratio };

const char* toString(FieldKind kind);
const char* toString(Unit unit);
// The value written to files: meters to 1 mm, degrees to 0.01 deg, seconds to 1 ms.
double roundForFile(double value, Unit unit);

struct FieldSpec {
  std::string name;
  FieldKind kind = FieldKind::Number;
  Unit unit = Unit::None;
  std::optional<double> minimum;
  std::optional<double> maximum;
  std::vector<std::string> choices;
  std::string description;
  bool required = true;          // a file without it is invalid; optional fields keep their default
  bool omit_when_empty = false;  // empty text is left out of files (notes)
  MirrorRule mirror = MirrorRule::Default;
  std::string mirror_group;        // JointTable: the group in the robot's mirror table ("arm", "leg", ...)
  std::vector<FieldSpec> columns;  // RecordList: one spec per column, in order

  FieldSpec& min(double v) {
    minimum = v;
    return *this;
  }
  FieldSpec& max(double v) {
    maximum = v;
    return *this;
  }
  FieldSpec& range(double lo, double hi) {
    minimum = lo;
    maximum = hi;
    return *this;
  }
  FieldSpec& oneOf(std::vector<std::string> options) {
    kind = FieldKind::Choice;
    choices = std::move(options);
    return *this;
  }
  FieldSpec& describe(std::string text) {
    description = std::move(text);
    return *this;
  }
  FieldSpec& optional() {
    required = false;
    return *this;
  }
  FieldSpec& omitWhenEmpty() {
    omit_when_empty = true;
    return *this;
  }
  FieldSpec& as(FieldKind k) {
    kind = k;
    return *this;
  }
  FieldSpec& mirrored(MirrorRule rule) {
    mirror = rule;
    return *this;
  }
  FieldSpec& mirroredByTable(std::string group) {
    mirror = MirrorRule::JointTable;
    mirror_group = std::move(group);
    return *this;
  }
};

// Conversion of one member type to and from JSON. Specialize it to bind a new member type.
template <class T>
struct FieldCodec;

#define BEHAVIOR_CORE_DECLARE_CODEC(T, DEFAULT_KIND)                                            \
  template <>                                                                                   \
  struct FieldCodec<T> {                                                                        \
    static constexpr FieldKind kind = DEFAULT_KIND;                                             \
    static void write(const T& value, const FieldSpec& spec, nlohmann::ordered_json& out);      \
    static std::string read(const nlohmann::ordered_json& in, const FieldSpec& spec, T& value); \
  };
BEHAVIOR_CORE_DECLARE_CODEC(bool, FieldKind::Boolean)
BEHAVIOR_CORE_DECLARE_CODEC(int, FieldKind::Integer)
BEHAVIOR_CORE_DECLARE_CODEC(double, FieldKind::Number)
BEHAVIOR_CORE_DECLARE_CODEC(std::string, FieldKind::Text)
BEHAVIOR_CORE_DECLARE_CODEC(std::vector<double>, FieldKind::NumberList)
#undef BEHAVIOR_CORE_DECLARE_CODEC

// One declared field, type-erased so generic code can serialize and edit it.
class Field {
 public:
  explicit Field(FieldSpec spec) : spec_(std::move(spec)) {}
  virtual ~Field() = default;
  Field(const Field&) = delete;
  Field& operator=(const Field&) = delete;

  const FieldSpec& spec() const { return spec_; }
  FieldSpec& spec() { return spec_; }
  const std::string& name() const { return spec_.name; }

  // Writes the value, rounded for files, into out.
  virtual void write(nlohmann::ordered_json& out) const = 0;
  // Reads and checks a value; on error returns the reason and leaves the member unchanged.
  virtual std::string read(const nlohmann::ordered_json& in) = 0;

 private:
  FieldSpec spec_;
};

template <class T>
class BoundField final : public Field {
 public:
  BoundField(FieldSpec spec, T* target) : Field(std::move(spec)), target_(target) {}
  const T& value() const { return *target_; }
  void write(nlohmann::ordered_json& out) const override { FieldCodec<T>::write(*target_, spec(), out); }
  std::string read(const nlohmann::ordered_json& in) override {
    T value = *target_;
    std::string error = FieldCodec<T>::read(in, spec(), value);
    if (error.empty()) *target_ = std::move(value);
    return error;
  }

 private:
  T* target_;
};

// The ordered fields of one definition.
class FieldSet {
 public:
  template <class T>
  FieldSpec& declare(std::string name, T* member, Unit unit = Unit::None) {
    FieldSpec spec;
    spec.name = std::move(name);
    spec.kind = FieldCodec<T>::kind;
    spec.unit = unit;
    if constexpr (FieldCodec<T>::kind == FieldKind::RecordList) spec.columns = FieldCodec<T>::columns();
    fields_.push_back(std::make_unique<BoundField<T>>(std::move(spec), member));
    return fields_.back()->spec();
  }

  const std::vector<std::unique_ptr<Field>>& all() const { return fields_; }
  Field* find(const std::string& name) const;
  // Position in declaration order (where sync records are kept), or all().size() when absent.
  std::size_t indexOf(const std::string& name) const;

 private:
  std::vector<std::unique_ptr<Field>> fields_;
};

}  // namespace behavior_core
