#include "bullet_sim/rigid_object.h"

#include <map>
#include <stdexcept>

namespace bullet_sim {
namespace {
Eigen::Isometry3d at(double x, double y, double z) { return Eigen::Isometry3d(Eigen::Translation3d(x, y, z)); }

void add(RigidObjectSpec& spec, const Shape& shape, const Eigen::Isometry3d& local, const Color& color) {
  VisualPart part;
  part.shape = shape;
  part.local = local;
  part.color = color;
  spec.parts.push_back(part);
}
}  // namespace

Color objectColor(const ObjectDescription& o, const Color& fallback) {
  static const std::map<std::string, Color> named{
      {"yellow", {0.95f, 0.85f, 0.1f}}, {"blue", {0.1f, 0.3f, 0.9f}},     {"red", {0.85f, 0.1f, 0.1f}},
      {"green", {0.1f, 0.7f, 0.2f}},    {"white", {0.95f, 0.95f, 0.95f}}, {"black", {0.08f, 0.08f, 0.08f}},
      {"grey", {0.5f, 0.5f, 0.5f}},     {"brown", {0.5f, 0.33f, 0.18f}},  {"orange", {0.95f, 0.5f, 0.1f}}};
  const std::string name = o.text("color", "");
  if (!name.empty()) {
    auto it = named.find(name);
    if (it == named.end()) throw std::runtime_error("object " + o.name + ": unknown color '" + name + "'");
    return it->second;
  }
  return {static_cast<float>(o.number("color.r", fallback.r)), static_cast<float>(o.number("color.g", fallback.g)),
          static_cast<float>(o.number("color.b", fallback.b))};
}

RigidObjectSpec makeRigidObjectSpec(const ObjectDescription& o) {
  RigidObjectSpec spec;
  const std::string& type = o.type;
  if (type == "box") {
    const double x = o.number("size.x", 0.3), y = o.number("size.y", 0.3), z = o.number("size.z", 0.3);
    add(spec, Shape::box(x, y, z), Eigen::Isometry3d::Identity(), objectColor(o, {0.6f, 0.45f, 0.3f}));
    spec.mass = o.number("mass", 1.0);
  } else if (type == "ball") {
    // A tennis-ball-sized ball by default: it bounces a little and rolls a long way.
    add(spec, Shape::sphere(o.number("radius", 0.033)), Eigen::Isometry3d::Identity(),
        objectColor(o, {0.95f, 0.85f, 0.1f}));
    spec.mass = o.number("mass", 0.057);
    spec.rolling_friction = 0.0005;
    spec.restitution = 0.6;
    spec.class_name = "sports_ball";
  } else if (type == "bottle" || type == "cup" || type == "cylinder") {
    const bool bottle = type == "bottle", cup = type == "cup";
    const double r = o.number("radius", bottle ? 0.035 : cup ? 0.04 : 0.05);
    const double h = o.number("height", bottle ? 0.24 : cup ? 0.1 : 0.2);
    const Color color = objectColor(o, bottle ? Color{0.2f, 0.6f, 0.3f} : Color{0.9f, 0.9f, 0.9f});
    if (bottle) {
      // Body plus a narrower neck, as a detector would expect a bottle to look.
      add(spec, Shape::cylinder(r, 0.7 * h), at(0, 0, 0.35 * h), color);
      add(spec, Shape::cylinder(0.4 * r, 0.3 * h), at(0, 0, 0.85 * h), color);
    } else
      add(spec, Shape::cylinder(r, h), at(0, 0, h / 2), color);
    spec.mass = o.number("mass", bottle ? 0.5 : cup ? 0.2 : 1.0);
    spec.center_of_mass = Eigen::Vector3d(0, 0, 0.4 * h);
    spec.class_name = bottle ? "bottle" : cup ? "cup" : "";
  } else if (type == "capsule" || type == "person") {
    const bool person = type == "person";
    const double r = o.number("radius", person ? 0.22 : 0.1);
    const double h = o.number("height", person ? 1.75 : 0.5);  // total, floor to top
    add(spec, Shape::capsule(r, std::max(0.0, h - 2 * r)), at(0, 0, h / 2), objectColor(o, {0.7f, 0.5f, 0.4f}));
    spec.mass = o.number("mass", 0.0);  // a person stands where put: static unless given a mass
    spec.center_of_mass = Eigen::Vector3d(0, 0, h / 2);
    spec.class_name = person ? "person" : "";
  } else if (type == "table") {
    const double length = o.number("length", 1.2), width = o.number("width", 0.7);
    const double height = o.number("height", 0.75), top = o.number("top_thickness", 0.04);
    const double leg = 0.05;
    const Color color = objectColor(o, {0.72f, 0.6f, 0.45f});
    add(spec, Shape::box(length, width, top), at(0, 0, height - top / 2), color);
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        add(spec, Shape::box(leg, leg, height - top),
            at(sx * (length / 2 - leg), sy * (width / 2 - leg), (height - top) / 2), {0.3f, 0.3f, 0.3f});
    spec.mass = o.number("mass", 0.0);
    spec.center_of_mass = Eigen::Vector3d(0, 0, 0.8 * height);
    spec.class_name = "table";
  } else if (type == "bin") {
    const double length = o.number("length", 0.36), width = o.number("width", 0.28);
    const double height = o.number("height", 0.2), wall = o.number("wall", 0.008);
    const Color color = objectColor(o, {0.5f, 0.5f, 0.5f});
    add(spec, Shape::box(length, width, wall), at(0, 0, wall / 2), color);
    for (double s : {-1.0, 1.0}) {
      add(spec, Shape::box(wall, width, height), at(s * (length - wall) / 2, 0, height / 2), color);
      add(spec, Shape::box(length - 2 * wall, wall, height), at(0, s * (width - wall) / 2, height / 2), color);
    }
    spec.mass = o.number("mass", 0.8);
    spec.center_of_mass = Eigen::Vector3d(0, 0, 0.3 * height);
    spec.class_name = "container";
  } else
    throw std::runtime_error("object " + o.name + ": unknown type '" + type + "'");
  spec.friction = o.number("friction", spec.friction);
  spec.class_name = o.text("class", spec.class_name);
  return spec;
}
}  // namespace bullet_sim
