#include "foxglove/ws_protocol.h"

#include <sstream>
#include <stdexcept>

#include "pipeline/json.h"

namespace vpf::foxglove {
namespace {

uint32_t unsigned_field(const Json& object, const char* name, const char* where) {
  const auto field = object.find(name);
  if (field == object.end() || !field->is_number_unsigned())
    throw std::invalid_argument(std::string(where) + ": \"" + name + "\" must be a non-negative integer");
  const uint64_t value = field->get<uint64_t>();
  if (value > UINT32_MAX) throw std::invalid_argument(std::string(where) + ": \"" + name + "\" exceeds 32 bits");
  return static_cast<uint32_t>(value);
}

const Json& array_field(const Json& object, const char* name, const char* op) {
  const auto field = object.find(name);
  if (field == object.end() || !field->is_array())
    throw std::invalid_argument(std::string(op) + ": \"" + name + "\" must be an array");
  return *field;
}

}  // namespace

std::string server_info_json(const std::string& name, const std::string& session_id) {
  return Json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", Json::array()},
              {"metadata", Json::object()},
              {"sessionId", session_id}}
      .dump();
}

std::string advertise_json(const std::vector<ChannelInfo>& channels) {
  Json list = Json::array();
  for (const ChannelInfo& c : channels)
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  return Json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string status_json(StatusLevel level, const std::string& message) {
  return Json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

ClientRequest parse_client_request(const std::string& text) {
  Json message;
  try {
    message = Json::parse(text);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("not JSON: ") + e.what());
  }
  if (!message.is_object() || !message.contains("op") || !message["op"].is_string())
    throw std::invalid_argument("a client message must be a JSON object with a string \"op\"");
  const std::string op = message["op"];
  if (op == "subscribe") {
    SubscribeRequest request;
    for (const Json& s : array_field(message, "subscriptions", "subscribe")) {
      if (!s.is_object()) throw std::invalid_argument("subscribe: each subscription must be an object");
      request.subscriptions.push_back(
          {unsigned_field(s, "id", "subscribe"), unsigned_field(s, "channelId", "subscribe")});
    }
    return request;
  }
  if (op == "unsubscribe") {
    UnsubscribeRequest request;
    for (const Json& id : array_field(message, "subscriptionIds", "unsubscribe")) {
      if (!id.is_number_unsigned() || id.get<uint64_t>() > UINT32_MAX)
        throw std::invalid_argument("unsubscribe: subscription ids must be non-negative 32-bit integers");
      request.subscription_ids.push_back(id.get<uint32_t>());
    }
    return request;
  }
  return OtherRequest{op};
}

std::array<uint8_t, 13> message_data_header(uint32_t subscription_id, uint64_t timestamp_ns) {
  std::array<uint8_t, 13> header{};
  header[0] = 0x01;
  for (int i = 0; i < 4; ++i) header[1 + i] = static_cast<uint8_t>(subscription_id >> (8 * i));
  for (int i = 0; i < 8; ++i) header[5 + i] = static_cast<uint8_t>(timestamp_ns >> (8 * i));
  return header;
}

bool offers_subprotocol(const std::string& header_value, const std::string& protocol) {
  std::stringstream in(header_value);
  std::string item;
  while (std::getline(in, item, ',')) {
    const size_t first = item.find_first_not_of(" \t");
    const size_t last = item.find_last_not_of(" \t");
    if (first != std::string::npos && item.substr(first, last - first + 1) == protocol) return true;
  }
  return false;
}

}  // namespace vpf::foxglove
