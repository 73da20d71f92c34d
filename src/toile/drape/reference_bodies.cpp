#include "toile/drape/reference_bodies.hpp"

#include <string>
#include <vector>

#include "toile/error.hpp"

namespace toile {
namespace {

// Landmarks as find_landmarks (this repository) finds them on the two
// bodies, loaded by load_body as they are published (both y up, facing +z,
// metres): GarmentCode's assets/bodies/mean_female.obj (Korosteleva &
// Sorkine-Hornung, "GarmentCode", 2023; MIT) and Garment-Pattern-Generator's
// data_generation/Bodies/f_smpl_template_TA_pose.obj (Korosteleva & Lee,
// "Generating datasets of 3D garments with sewing patterns", 2021; MIT; the
// SMPL female template, Loper et al. 2015, CC BY 4.0). To redo them, load
// each body and print its landmarks (docs/formats/landmarks.md).
ReferenceBody make(std::string_view name, std::string_view source,
                   std::vector<std::pair<const char*, Eigen::Vector3d>> points) {
  ReferenceBody body{name, source, {}};
  for (const auto& [landmark, p] : points) body.landmarks.points[landmark] = p;
  return body;
}

std::vector<ReferenceBody> build() {
  return {
      make("garmentcode", "GarmentCode mean_female.obj",
           {
               {"ankle_left", {0.1075, 0.1163, -0.0475}},
               {"ankle_right", {-0.1054, 0.1219, -0.0445}},
               {"armpit_left", {0.1732, 1.2489, -0.0051}},
               {"armpit_right", {-0.1744, 1.2469, -0.0544}},
               {"bust", {0.0023, 1.1855, 0.0130}},
               {"bust_back", {0.0023, 1.1855, -0.1124}},
               {"bust_front", {0.0023, 1.1855, 0.1306}},
               {"bust_left", {0.1590, 1.1855, 0.0130}},
               {"bust_right", {-0.1534, 1.1855, 0.0130}},
               {"crotch", {-0.0000, 0.7579, -0.0126}},
               {"elbow_left", {0.3386, 1.1323, -0.0035}},
               {"elbow_right", {-0.3343, 1.1315, 0.0006}},
               {"hips", {-0.0003, 0.8531, -0.0157}},
               {"hips_back", {-0.0003, 0.8531, -0.1355}},
               {"hips_front", {-0.0003, 0.8531, 0.1184}},
               {"hips_left", {0.1876, 0.8531, -0.0157}},
               {"hips_right", {-0.1870, 0.8531, -0.0157}},
               {"knee_left", {0.1014, 0.4709, -0.0239}},
               {"knee_right", {-0.0993, 0.4709, -0.0197}},
               {"mid_shoulder_left", {0.1217, 1.3775, -0.0052}},
               {"mid_shoulder_right", {-0.1165, 1.3802, -0.0033}},
               {"neck", {0.0028, 1.4293, 0.0116}},
               {"neck_back", {0.0028, 1.4293, -0.0483}},
               {"neck_front", {0.0028, 1.4293, 0.0819}},
               {"neck_shoulder_left", {0.0647, 1.3907, 0.0116}},
               {"neck_shoulder_right", {-0.0595, 1.3928, 0.0116}},
               {"shoulder_left", {0.1788, 1.3683, -0.0219}},
               {"shoulder_right", {-0.1734, 1.3683, -0.0181}},
               {"underbust", {0.0021, 1.1467, 0.0099}},
               {"underbust_back", {0.0021, 1.1467, -0.1004}},
               {"underbust_front", {0.0021, 1.1467, 0.1201}},
               {"underbust_left", {0.1493, 1.1467, 0.0099}},
               {"underbust_right", {-0.1447, 1.1467, 0.0099}},
               {"waist", {0.0022, 1.0803, 0.0148}},
               {"waist_back", {0.0022, 1.0803, -0.0772}},
               {"waist_front", {0.0022, 1.0803, 0.1303}},
               {"waist_left", {0.1417, 1.0803, 0.0148}},
               {"waist_right", {-0.1381, 1.0803, 0.0148}},
               {"wrist_left", {0.5096, 0.9969, 0.0269}},
               {"wrist_right", {-0.5061, 0.9957, 0.0302}},
           }),
      make("garment_pattern_generator", "Garment-Pattern-Generator f_smpl_template_TA_pose.obj",
           {
               {"ankle_left", {0.3375, -0.9509, -0.0345}},
               {"ankle_right", {-0.3375, -0.9456, -0.0331}},
               {"armpit_left", {0.2148, 0.1537, -0.0406}},
               {"armpit_right", {-0.2136, 0.1490, -0.0456}},
               {"bust", {0.0003, 0.0714, 0.0184}},
               {"bust_back", {0.0003, 0.0714, -0.1074}},
               {"bust_front", {0.0003, 0.0714, 0.1359}},
               {"bust_left", {0.1573, 0.0714, 0.0184}},
               {"bust_right", {-0.1554, 0.0714, 0.0184}},
               {"crotch", {-0.0001, -0.3597, 0.0150}},
               {"elbow_left", {0.4305, 0.2104, -0.0307}},
               {"elbow_right", {-0.4207, 0.2076, -0.0325}},
               {"hips", {0.0006, -0.2658, 0.0100}},
               {"hips_back", {0.0006, -0.2658, -0.1139}},
               {"hips_front", {0.0006, -0.2658, 0.1476}},
               {"hips_left", {0.1922, -0.2658, 0.0100}},
               {"hips_right", {-0.1928, -0.2658, 0.0100}},
               {"knee_left", {0.1981, -0.6137, 0.0056}},
               {"knee_right", {-0.2005, -0.6137, 0.0042}},
               {"mid_shoulder_left", {0.1378, 0.2698, -0.0180}},
               {"mid_shoulder_right", {-0.1372, 0.2664, -0.0205}},
               {"neck", {0.0004, 0.3070, 0.0046}},
               {"neck_back", {0.0004, 0.3070, -0.0505}},
               {"neck_front", {0.0004, 0.3070, 0.0655}},
               {"neck_shoulder_left", {0.0608, 0.2792, 0.0046}},
               {"neck_shoulder_right", {-0.0608, 0.2721, 0.0046}},
               {"shoulder_left", {0.2148, 0.2567, -0.0406}},
               {"shoulder_right", {-0.2136, 0.2541, -0.0456}},
               {"underbust", {0.0005, 0.0393, 0.0159}},
               {"underbust_back", {0.0005, 0.0393, -0.1001}},
               {"underbust_front", {0.0005, 0.0393, 0.1305}},
               {"underbust_left", {0.1522, 0.0393, 0.0159}},
               {"underbust_right", {-0.1504, 0.0393, 0.0159}},
               {"waist", {-0.0012, -0.0463, 0.0306}},
               {"waist_back", {-0.0012, -0.0463, -0.0663}},
               {"waist_front", {-0.0012, -0.0463, 0.1513}},
               {"waist_left", {0.1393, -0.0463, 0.0306}},
               {"waist_right", {-0.1412, -0.0463, 0.0306}},
               {"wrist_left", {0.6334, 0.2166, -0.0370}},
               {"wrist_right", {-0.6173, 0.2133, -0.0399}},
           }),
  };
}

}  // namespace

std::span<const ReferenceBody> reference_bodies() {
  static const std::vector<ReferenceBody> bodies = build();
  return bodies;
}

const ReferenceBody& reference_body(const std::string& name) {
  std::string known;
  for (const ReferenceBody& body : reference_bodies()) {
    if (body.name == name) return body;
    known += (known.empty() ? "" : ", ") + std::string(body.name);
  }
  throw InputError("the pattern was placed for the body '" + name +
                   "', which Toile does not know (known: " + known + ")");
}

}  // namespace toile
