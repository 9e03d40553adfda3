#pragma once
// The Foxglove WebSocket protocol, subprotocol "foxglove.websocket.v1"
// (github.com/foxglove/ws-protocol, docs/spec.md): the server's JSON messages, the
// client's subscribe / unsubscribe, and the binary Message Data frame. Pure functions,
// no sockets: foxglove/ws_server.h sends and receives them.

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace vpf::foxglove {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";

struct ChannelInfo {
  uint32_t id = 0;
  std::string topic;
  std::string encoding;         // "cdr"
  std::string schema_name;      // "foxglove::RawImage", "vpf::msg::Action"
  std::string schema;           // the OMG IDL text
  std::string schema_encoding;  // "omgidl"
};

std::string server_info_json(const std::string& name, const std::string& session_id);
std::string advertise_json(const std::vector<ChannelInfo>& channels);
enum class StatusLevel { info = 0, warning = 1, error = 2 };
std::string status_json(StatusLevel level, const std::string& message);

struct Subscription {
  uint32_t id;          // chosen by the client
  uint32_t channel_id;  // from an advertisement
};
struct SubscribeRequest {
  std::vector<Subscription> subscriptions;
};
struct UnsubscribeRequest {
  std::vector<uint32_t> subscription_ids;
};
// Anything else a client may send (parameters, services, ...): this server does not offer it.
struct OtherRequest {
  std::string op;
};
using ClientRequest = std::variant<SubscribeRequest, UnsubscribeRequest, OtherRequest>;
// Throws std::invalid_argument naming what is wrong (not JSON, no "op", a field of the wrong type).
ClientRequest parse_client_request(const std::string& text);

// The 13 bytes before a message's payload: opcode 0x01, subscription id, receive time
// (nanoseconds), little endian.
std::array<uint8_t, 13> message_data_header(uint32_t subscription_id, uint64_t timestamp_ns);

// Whether a Sec-WebSocket-Protocol header value ("a, b, c") offers `protocol`.
bool offers_subprotocol(const std::string& header_value, const std::string& protocol);

}  // namespace vpf::foxglove
