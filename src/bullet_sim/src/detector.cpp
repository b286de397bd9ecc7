#include "bullet_sim/detector.h"

#include <algorithm>
#include <map>

namespace bullet_sim {
namespace {
const char* const kClasses[] = {"door_lever", "door_knob", "push_bar",  "door_panel", "sports_ball",
                                "bottle",     "cup",       "container", "table",      "person"};

struct Extent {
  int min_x, min_y, max_x, max_y, pixels;
};
}  // namespace

std::vector<Detection2D> detect(const RenderedImage& image, const std::vector<InstanceInfo>& instances,
                                const DetectorConfig& config, SeededRandom& random) {
  std::map<int, const InstanceInfo*> by_id;
  for (const auto& info : instances)
    if (!info.class_name.empty()) by_id[info.id] = &info;

  std::map<int, Extent> extents;
  for (int v = 0; v < image.height; ++v)
    for (int u = 0; u < image.width; ++u) {
      const int id = image.instance[v * image.width + u];
      if (!id || !by_id.count(id)) continue;
      auto [it, fresh] = extents.try_emplace(id, Extent{u, v, u, v, 0});
      Extent& e = it->second;
      e.min_x = std::min(e.min_x, u);
      e.max_x = std::max(e.max_x, u);
      e.min_y = std::min(e.min_y, v);
      e.max_y = std::max(e.max_y, v);
      ++e.pixels;
    }

  const double area_scale = image.width * image.height / (320.0 * 180.0);
  const int min_pixels = std::max(1, static_cast<int>(config.min_pixels * area_scale));
  std::vector<Detection2D> out;
  for (const auto& [id, e] : extents)  // map order: the draw sequence depends only on the scene
  {
    const bool missed = random.chance(config.miss_probability);
    const double jitter = random.normal() * config.confidence_jitter;
    if (e.pixels < min_pixels || missed) continue;
    Detection2D d;
    d.class_name = by_id[id]->class_name;
    d.confidence = std::clamp(config.confidence_mean + jitter, 0.05, 0.99);
    d.x = e.min_x;
    d.y = e.min_y;
    d.width = e.max_x - e.min_x + 1;
    d.height = e.max_y - e.min_y + 1;
    d.mask.assign(d.width * d.height, 0);
    for (int v = 0; v < d.height; ++v)
      for (int u = 0; u < d.width; ++u)
        if (image.instance[(d.y + v) * image.width + d.x + u] == id) d.mask[v * d.width + u] = 255;
    out.push_back(std::move(d));
  }
  // False positives: a low-confidence box of a random class somewhere in the image.
  if (random.chance(config.false_positive_rate)) {
    Detection2D d;
    d.class_name = kClasses[static_cast<int>(random.uniform() * 10) % 10];
    d.confidence = 0.25 + 0.2 * random.uniform();
    d.width = std::max(4, static_cast<int>(image.width * (0.03 + 0.1 * random.uniform())));
    d.height = std::max(4, static_cast<int>(image.height * (0.03 + 0.1 * random.uniform())));
    d.x = static_cast<int>((image.width - d.width) * random.uniform());
    d.y = static_cast<int>((image.height - d.height) * random.uniform());
    d.mask.assign(d.width * d.height, 255);
    out.push_back(std::move(d));
  }
  return out;
}
}  // namespace bullet_sim
