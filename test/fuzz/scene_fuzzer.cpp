// libFuzzer target for the behavior scene's inputs from outside the process: object definitions as
// JSON (what SceneAction hands the scene), interleaved with detections and refreshes; and the
// detection decoding (organized clouds and masks as other processes send them). Nothing may crash
// or hang; refusals must give a reason; every frame the scene holds must be finite; the object
// definitions it reports must be a JSON array; a centroid, when there is one, must be finite.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <fuzzer/FuzzedDataProvider.h>
#include <nlohmann/json.hpp>

#include <sensor_msgs/PointField.h>

#include "scene_objects_plugins/mask_points.h"
#include "scene_objects_plugins/scene.h"

using namespace scene_objects_plugins;

namespace {

const char* kTypes[] = {"DetectedObject", "CompositeFrame", "ApproachTable", "Door", "DoorFrame", "DoorPanel"};
const char* kClasses[] = {"sports_ball", "cup", "door_lever", "door_panel", ""};
const char* kNames[] = {"ball", "cup", "approach", "hybrid", "pelvis", "scene/ball", "ball/part", ""};
const char* kShapes[] = {"sphere", "capsule", "box", "cone"};

std::string pick(FuzzedDataProvider& in, const char* const* options, std::size_t count) {
  return options[in.ConsumeIntegralInRange<std::size_t>(0, count - 1)];
}

std::string lookupPelvis(const std::string& frame, Eigen::Isometry3d& pose) {
  if (frame != "pelvis") return "no frame '" + frame + "'";
  pose = Eigen::Isometry3d::Identity();
  return "";
}

void fuzzScene(FuzzedDataProvider& in) {
  Scene scene(builtinObjectTypes());
  scene.setFrameLookup(lookupPelvis);
  scene.setOccupancyMap(std::make_shared<scene_objects_plugins::OccupancyMap>());
  double t = 0.0;
  for (int step = 0; step < 64 && in.remaining_bytes() > 0; ++step) {
    t += in.ConsumeFloatingPointInRange<double>(0.0, 1.0);
    switch (in.ConsumeIntegralInRange<int>(0, 5)) {
      case 0: {  // a detection batch
        std::vector<RawDetection> batch(in.ConsumeIntegralInRange<int>(0, 4));
        for (auto& d : batch) {
          d.class_name = pick(in, kClasses, 5);
          d.confidence = in.ConsumeFloatingPointInRange<double>(-1.0, 2.0);
          for (int i = 0; i < 3; ++i) d.position[i] = in.ConsumeFloatingPointInRange<double>(-100.0, 100.0);
          if (in.ConsumeBool()) {  // its mask's points, for the objects fitted to points
            auto points = std::make_shared<std::vector<Eigen::Vector3f>>();
            for (int i = in.ConsumeIntegralInRange<int>(0, 300); i > 0; --i) {
              points->emplace_back(in.ConsumeFloatingPointInRange<float>(-3.0f, 3.0f),
                                   in.ConsumeFloatingPointInRange<float>(-3.0f, 3.0f),
                                   in.ConsumeFloatingPointInRange<float>(-3.0f, 3.0f));
            }
            d.points = points;
          }
        }
        Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
        camera.translation().z() = in.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
        if (in.ConsumeBool()) {  // the image's cloud, for the objects that read points
          auto cloud = std::make_shared<ImageCloud>();
          cloud->stamp = t;
          cloud->viewpoint = camera.translation();
          for (int i = in.ConsumeIntegralInRange<int>(0, 300); i > 0; --i) {
            cloud->points.emplace_back(in.ConsumeFloatingPointInRange<float>(-1.0f, 3.0f),
                                       in.ConsumeFloatingPointInRange<float>(-1.0f, 1.0f),
                                       in.ConsumeFloatingPointInRange<float>(-1.0f, 2.0f));
          }
          // Its organized part (any size, NaNs, any intrinsics): the occupancy map's input.
          auto& organized = cloud->organized;
          organized.width = in.ConsumeIntegralInRange<unsigned>(0, 16);
          organized.height = in.ConsumeIntegralInRange<unsigned>(0, 16);
          const bool whole = in.ConsumeBool();  // else one point short, a malformed cloud
          const std::size_t count = std::size_t(organized.width) * organized.height;
          for (std::size_t i = 0; i + (whole ? 0 : 1) < count; ++i)
            organized.points.emplace_back(
                in.ConsumeFloatingPointInRange<float>(-5.0f, 5.0f), in.ConsumeFloatingPointInRange<float>(-5.0f, 5.0f),
                in.ConsumeBool() ? std::nanf("") : in.ConsumeFloatingPointInRange<float>(-1.0f, 6.0f));
          cloud->camera_in_world = camera;
          cloud->intrinsics = {in.ConsumeFloatingPointInRange<double>(-10.0, 500.0),
                               in.ConsumeFloatingPointInRange<double>(-10.0, 500.0),
                               in.ConsumeFloatingPointInRange<double>(-50.0, 50.0),
                               in.ConsumeFloatingPointInRange<double>(-50.0, 50.0)};
          scene.setCloud(cloud);
          behavior_core::ShapeQuery region;
          region.shape = pick(in, kShapes, 4);
          region.frame = in.ConsumeBool() ? "pelvis" : "scene/" + pick(in, kNames, 8);
          region.radius = in.ConsumeFloatingPointInRange<double>(0.0, 3.0);
          region.size_x = region.size_y = region.size_z = in.ConsumeFloatingPointInRange<double>(0.0, 5.0);
          behavior_core::OccupancyQueryResult occupied;
          if (!scene.countOccupiedInShape(region, t, occupied).empty() && occupied.occupied != 0) std::abort();
        }
        for (int repeat = in.ConsumeIntegralInRange<int>(1, 5); repeat > 0; --repeat, t += 0.1) {
          scene.addDetections(t, batch, camera, t);
        }
        break;
      }
      case 1: {  // a setup with arbitrary JSON, or with fields built from known keys
        std::string type = pick(in, kTypes, 6);
        std::string name = in.ConsumeBool() ? pick(in, kNames, 8) : in.ConsumeRandomLengthString(12);
        std::string fields = in.ConsumeRandomLengthString(256);
        if (in.ConsumeBool()) {
          nlohmann::ordered_json j = {{"detectionClass", pick(in, kClasses, 5)},
                                      {"frameA", pick(in, kNames, 8)},
                                      {"frameB", pick(in, kNames, 8)},
                                      {"mode", in.ConsumeBool() ? "approach" : "hybrid"},
                                      {"distance", in.ConsumeFloatingPointInRange<double>(-20.0, 20.0)},
                                      {"rule", in.ConsumeBool() ? "leftmost" : "nearest"},
                                      {"frozen", in.ConsumeBool()}};
          if (type == "DetectedObject") {
            for (const char* key : {"frameA", "frameB", "mode", "distance"}) j.erase(key);
          } else if (type == "ApproachTable") {
            j = {{"minPoints", in.ConsumeIntegralInRange<int>(-5, 50)},
                 {"start", in.ConsumeFloatingPointInRange<double>(-1.0, 4.0)},
                 {"range", in.ConsumeFloatingPointInRange<double>(-1.0, 6.0)},
                 {"leftFoot", "pelvis"},
                 {"rightFoot", in.ConsumeBool() ? "pelvis" : pick(in, kNames, 8)}};
          } else if (type == "DoorFrame") {
            j = {{"door", pick(in, kNames, 8)},
                 {"minPostPoints", in.ConsumeIntegralInRange<int>(-5, 50)},
                 {"minRecessPoints", in.ConsumeIntegralInRange<int>(-5, 20)},
                 {"capsuleRadius", in.ConsumeFloatingPointInRange<double>(-0.1, 2.0)},
                 {"postOffset", in.ConsumeFloatingPointInRange<double>(-0.1, 1.0)},
                 {"maxSweepDeg", in.ConsumeFloatingPointInRange<double>(-10.0, 200.0)}};
          } else {
            for (const char* key : {"detectionClass", "rule"}) j.erase(key);
          }
          fields = j.dump();
        }
        scene.setupObject(type, name, fields, t);  // a refusal's reason is checked by the unit tests
        break;
      }
      case 2: scene.setObjectFrozen(pick(in, kNames, 8), in.ConsumeBool(), t); break;
      case 3: scene.deleteObject(pick(in, kNames, 8)); break;
      case 4: scene.refresh(t); break;
      default:
        if (in.ConsumeIntegralInRange<int>(0, 7) == 0) scene.clearObjects();
        break;
    }
    for (const auto& name : scene.objectNames()) {
      std::string reason;
      if (!scene.objectReady(name, t, reason) && reason.empty()) std::abort();  // a refusal must say why
    }
    for (const auto& frame : scene.frames()) {
      if (!frame.pose_in_world.matrix().allFinite()) std::abort();
    }
  }
  auto definitions = nlohmann::ordered_json::parse(scene.objectDefinitions(), nullptr, false);
  if (definitions.is_discarded() || !definitions.is_array()) std::abort();
}

void fuzzDecoding(FuzzedDataProvider& in) {
  sensor_msgs::PointCloud2 message;
  message.width = in.ConsumeIntegralInRange<std::uint32_t>(0, 40);
  message.height = in.ConsumeIntegralInRange<std::uint32_t>(0, 30);
  message.point_step = in.ConsumeIntegralInRange<std::uint32_t>(0, 20);
  message.row_step = in.ConsumeBool() ? message.point_step * message.width : in.ConsumeIntegral<std::uint32_t>();
  message.is_bigendian = in.ConsumeIntegralInRange<int>(0, 15) == 0;
  for (const char* name : {"x", "y", "z"}) {
    if (in.ConsumeIntegralInRange<int>(0, 15) == 0) continue;
    sensor_msgs::PointField field;
    field.name = name;
    field.offset = in.ConsumeIntegralInRange<std::uint32_t>(0, 20);
    field.datatype = in.ConsumeBool() ? sensor_msgs::PointField::FLOAT32 : in.ConsumeIntegral<std::uint8_t>();
    field.count = in.ConsumeIntegralInRange<std::uint32_t>(0, 2);
    message.fields.push_back(field);
  }
  std::size_t data_size = std::min<std::size_t>(std::size_t(message.row_step) * message.height, 40 * 30 * 20);
  if (in.ConsumeBool()) data_size = in.ConsumeIntegralInRange<std::size_t>(0, data_size + 8);
  message.data = in.ConsumeBytes<std::uint8_t>(data_size);
  message.data.resize(data_size, 0x7f);

  behavior_msgs::DetectionArray detections;
  detections.image_width = in.ConsumeBool() ? message.width : in.ConsumeIntegralInRange<std::uint32_t>(0, 64);
  detections.image_height = in.ConsumeBool() ? message.height : in.ConsumeIntegralInRange<std::uint32_t>(0, 64);
  for (int i = in.ConsumeIntegralInRange<int>(0, 4); i > 0; --i) {
    behavior_msgs::Detection d;
    d.class_name = in.ConsumeRandomLengthString(16);
    d.confidence = in.ConsumeFloatingPoint<float>();
    d.box.x_offset = in.ConsumeIntegral<std::uint32_t>() % 64;
    d.box.y_offset = in.ConsumeIntegral<std::uint32_t>() % 64;
    d.box.width =
        in.ConsumeBool() ? in.ConsumeIntegral<std::uint32_t>() : in.ConsumeIntegralInRange<std::uint32_t>(0, 40);
    d.box.height =
        in.ConsumeBool() ? in.ConsumeIntegral<std::uint32_t>() : in.ConsumeIntegralInRange<std::uint32_t>(0, 30);
    d.mask.width = in.ConsumeBool() ? d.box.width : in.ConsumeIntegralInRange<std::uint32_t>(0, 40);
    d.mask.height = in.ConsumeBool() ? d.box.height : in.ConsumeIntegralInRange<std::uint32_t>(0, 30);
    d.mask.step = in.ConsumeBool() ? d.mask.width : in.ConsumeIntegral<std::uint32_t>();
    d.mask.encoding = in.ConsumeBool() ? "mono8" : in.ConsumeRandomLengthString(8);
    d.mask.data = in.ConsumeBytes<std::uint8_t>(in.ConsumeIntegralInRange<std::size_t>(0, 40 * 30 + 8));
    detections.detections.push_back(std::move(d));
  }

  OrganizedCloud cloud;
  std::string error = decodeCloud(message, cloud);
  if (!error.empty()) return;
  if (cloud.points.size() != std::size_t(cloud.width) * cloud.height) std::abort();
  const auto result = centroidDetections(detections, cloud, in.ConsumeIntegralInRange<std::size_t>(0, 10));
  if (result.size() != detections.detections.size()) std::abort();
  for (const auto& d : result) {
    if (d.reason.empty() && !d.centroid.allFinite()) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  if (in.ConsumeBool()) {
    fuzzScene(in);
  } else {
    fuzzDecoding(in);
  }
  return 0;
}
