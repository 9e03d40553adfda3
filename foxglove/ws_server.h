#pragma once
// A Foxglove WebSocket server (foxglove/ws_protocol.h): clients connect with the
// "foxglove.websocket.v1" subprotocol, get the server info and every channel advertised,
// subscribe, and receive each published message of their channels as a binary frame.
//
// Threads: one I/O thread (Boost.Beast, asynchronous) owns every socket. publish() may be
// called from any thread; it never blocks on a client. A client that reads more slowly
// than messages come loses messages (counted), never the others' and never the publisher's
// time: this is a live view, the recorder is the lossless path.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "foxglove/ws_protocol.h"

namespace vpf::foxglove {

struct ServerOptions {
  std::string address = "0.0.0.0";  // every interface: Foxglove runs on another machine
  uint16_t port = 8765;             // 0: any free port (see port())
  std::string name = "vpf bridge";
  size_t client_queue_bytes = 16 << 20;  // per client; messages beyond it are dropped
};

struct ServerStats {
  uint64_t clients_connected = 0;  // since start
  uint64_t clients_now = 0;
  uint64_t messages_sent = 0;     // queued to a client's socket
  uint64_t messages_dropped = 0;  // a client's queue was full
};

class FoxgloveServer {
 public:
  // Listens at once; throws InputError naming the address and port when it cannot.
  explicit FoxgloveServer(const ServerOptions& options);
  ~FoxgloveServer();  // closes every connection
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  uint16_t port() const;  // the port listened on
  // A new channel (its id is set here), advertised to every connected client and to each
  // one that connects later.
  uint32_t add_channel(ChannelInfo channel);
  bool has_subscribers(uint32_t channel_id) const;
  void publish(uint32_t channel_id, uint64_t timestamp_ns, const uint8_t* data, size_t size);
  ServerStats stats() const;

  class Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace vpf::foxglove
