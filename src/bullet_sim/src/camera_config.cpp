#include "bullet_sim/camera_model.h"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace bullet_sim {
CameraConfig loadCameraConfig(const std::string& path) {
  CameraConfig c;
  try {
    const YAML::Node node = YAML::LoadFile(path)["head_camera"];
    if (!node) return c;
    auto read = [&](const char* key, auto& value) {
      if (node[key]) value = node[key].as<std::remove_reference_t<decltype(value)>>();
    };
    read("frame", c.frame);
    read("width", c.width);
    read("height", c.height);
    read("full_res_width", c.full_res_width);
    read("full_res_height", c.full_res_height);
    read("horizontal_fov_deg", c.horizontal_fov_deg);
    read("rate", c.rate);
    read("min_range", c.min_range);
    read("max_range", c.max_range);
    read("baseline", c.baseline);
    read("disparity_sigma_px", c.disparity_sigma_px);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("camera config in " + path + ": " + e.what());
  }
  return c;
}
}  // namespace bullet_sim
