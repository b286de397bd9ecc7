#pragma once
// A field that holds a list of records, each with the same declared columns (a walk's footsteps:
// side, x, y, z, yawDeg). A row type declares its columns the way a definition declares fields:
//   struct Footstep {
//     std::string side = "left"; double x = 0;
//     void declareColumns(behavior_core::FieldSet& columns) {
//       columns.declare("side", &side).oneOf({"left", "right"}).mirrored(MirrorRule::SwapSides);
//       columns.declare("x", &x, Unit::Meters);
//     }
//   };
//   fields().declare("footsteps", &footsteps);   // std::vector<Footstep>
// Files hold a JSON array of objects; every column's spec (range, unit, mirror rule) applies.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "behavior_core/field.h"

namespace behavior_core {

template <class Row>
struct FieldCodec<std::vector<Row>> {
  static constexpr FieldKind kind = FieldKind::RecordList;

  static std::vector<FieldSpec> columns() {
    Row row;
    FieldSet set;
    row.declareColumns(set);
    std::vector<FieldSpec> specs;
    for (const auto& column : set.all()) specs.push_back(column->spec());
    return specs;
  }

  static void write(const std::vector<Row>& rows, const FieldSpec&, nlohmann::ordered_json& out) {
    out = nlohmann::ordered_json::array();
    for (const Row& row : rows) {
      Row copy = row;
      FieldSet set;
      copy.declareColumns(set);
      nlohmann::ordered_json record = nlohmann::ordered_json::object();
      for (const auto& column : set.all()) column->write(record[column->name()]);
      out.push_back(std::move(record));
    }
  }

  static std::string read(const nlohmann::ordered_json& in, const FieldSpec&, std::vector<Row>& rows) {
    if (!in.is_array()) return std::string("expected a list of records, got ") + in.type_name();
    std::vector<Row> parsed(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      const std::string where = "element " + std::to_string(i);
      if (!in[i].is_object()) return where + ": expected an object, got " + in[i].type_name();
      FieldSet set;
      parsed[i].declareColumns(set);
      for (const auto& [key, value] : in[i].items())
        if (!set.find(key)) return where + ": unknown key '" + key + "'";
      for (const auto& column : set.all()) {
        auto found = in[i].find(column->name());
        if (found == in[i].end()) {
          if (column->spec().required) return where + ": missing '" + column->name() + "'";
          continue;
        }
        std::string error = column->read(*found);
        if (!error.empty()) return where + " '" + column->name() + "': " + error;
      }
    }
    rows = std::move(parsed);
    return {};
  }
};

}  // namespace behavior_core
