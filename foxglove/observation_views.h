#pragma once
// What Foxglove shows of a vpf observation, as CDR messages of Foxglove's own schemas:
//  - foxglove/envN/camera: foxglove::RawImage, the 64 x 64 rgb8 camera image, frame envN/camera;
//  - foxglove/envN/tf: foxglove::FrameTransform, twice per observation: workbench -> envN/tcp
//    (the TCP pose: position, and yaw about z) and envN/tcp -> envN/camera (the camera looks
//    straight down; image up is the TCP's +x, the optical frame's +z points into the bench).
// One pair of channels per environment id, so that several sims in one recording stay apart.
// Timestamps are the observation's DDS source time (wall clock), the time line Foxglove plays.

#include <cstdint>
#include <string>
#include <vector>

#include "idl/vpf_topics.h"

namespace vpf::foxglove {

// Schema names as Foxglove requires them for OMG IDL schemas (the root type's scoped name).
inline constexpr const char* kRawImageSchema = "foxglove::RawImage";
inline constexpr const char* kFrameTransformSchema = "foxglove::FrameTransform";
inline constexpr const char* kSchemaEncoding = "omgidl";
inline constexpr const char* kMessageEncoding = "cdr";
inline constexpr const char* kWorkbenchFrame = "workbench";

// foxglove/foxglove_schemas.idl: the text of both schemas (every type either one uses).
const std::string& schema_text();

std::string camera_topic(uint32_t env_id);     // "foxglove/env0/camera"
std::string transform_topic(uint32_t env_id);  // "foxglove/env0/tf"
bool is_foxglove_topic(const std::string& topic);

// Serialized messages (CDR, little endian, with its 4-byte encapsulation header).
std::vector<uint8_t> camera_image_cdr(const msg::Observation& observation, int64_t stamp_ns);
std::vector<uint8_t> tcp_transform_cdr(const msg::Observation& observation, int64_t stamp_ns);
std::vector<uint8_t> camera_mount_cdr(uint32_t env_id, int64_t stamp_ns);

}  // namespace vpf::foxglove
