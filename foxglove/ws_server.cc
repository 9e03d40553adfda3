#include "foxglove/ws_server.h"

#include <atomic>
#include <chrono>
#include <deque>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "pipeline/clock.h"
#include "pipeline/errors.h"
#include "pipeline/log.h"

namespace vpf::foxglove {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

// One frame on its way to a client: a text message, or a message header of the client's
// own (its subscription id) before a payload shared by every client.
struct Frame {
  bool binary = false;
  std::array<uint8_t, 13> header{};
  std::shared_ptr<const std::string> text;
  std::shared_ptr<const std::vector<uint8_t>> payload;
  size_t size() const { return binary ? header.size() + payload->size() : text->size(); }
};

}  // namespace

class Session;

class FoxgloveServer::Impl {
 public:
  explicit Impl(const ServerOptions& options);
  ~Impl();

  uint16_t port() const { return port_; }
  uint32_t add_channel(ChannelInfo channel);
  bool has_subscribers(uint32_t channel_id) const;
  void publish(uint32_t channel_id, uint64_t timestamp_ns, const uint8_t* data, size_t size);
  ServerStats stats() const;

  // For sessions (on the I/O thread).
  void session_ready(const std::shared_ptr<Session>& session);
  void session_closed(const Session* session);
  bool has_channel(uint32_t channel_id) const;
  const ServerOptions& options() const { return options_; }
  std::atomic<uint64_t> sent{0}, dropped{0};

 private:
  void accept_next();

  ServerOptions options_;
  net::io_context io_;
  net::executor_work_guard<net::io_context::executor_type> work_;
  tcp::acceptor acceptor_;
  uint16_t port_ = 0;
  std::string session_id_;
  mutable std::mutex channels_mutex_;  // taken before sessions_mutex_, never after
  std::vector<ChannelInfo> channels_;
  mutable std::mutex sessions_mutex_;
  std::vector<std::shared_ptr<Session>> sessions_;
  std::atomic<uint64_t> connected_{0};
  std::promise<void> io_done_;
  std::thread io_thread_;
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, FoxgloveServer::Impl& server) : ws_(std::move(socket)), server_(server) {}

  void start() {
    beast::get_lowest_layer(ws_).expires_after(std::chrono::seconds(30));  // the HTTP upgrade request
    http::async_read(ws_.next_layer(), buffer_, request_,
                     [self = shared_from_this()](beast::error_code error, size_t) { self->on_request(error); });
  }

  // From any thread.
  std::optional<uint32_t> subscription_for(uint32_t channel_id) const {
    std::lock_guard lock(subscriptions_mutex_);
    const auto found = subscription_by_channel_.find(channel_id);
    if (found == subscription_by_channel_.end()) return std::nullopt;
    return found->second;
  }
  void send_text(std::string text) {
    Frame frame;
    frame.text = std::make_shared<const std::string>(std::move(text));
    post(std::move(frame), false);
  }
  void send_message(uint32_t subscription_id, uint64_t timestamp_ns,
                    std::shared_ptr<const std::vector<uint8_t>> payload) {
    Frame frame;
    frame.binary = true;
    frame.header = message_data_header(subscription_id, timestamp_ns);
    frame.payload = std::move(payload);
    post(std::move(frame), true);
  }
  void close() {
    net::post(ws_.get_executor(), [self = shared_from_this()] {
      if (!self->open_) return;
      self->ws_.async_close(websocket::close_code::going_away, [self](beast::error_code) {});
    });
  }

 private:
  void on_request(beast::error_code error) {
    if (error) return;
    if (!websocket::is_upgrade(request_)) {
      reject(http::status::upgrade_required,
             "vpf bridge serves the Foxglove WebSocket protocol: open Foxglove and "
             "connect to ws://HOST:PORT\n");
      return;
    }
    if (!offers_subprotocol(std::string(request_[http::field::sec_websocket_protocol]), kSubprotocol)) {
      reject(http::status::bad_request, std::string("vpf bridge speaks only the subprotocol ") + kSubprotocol + "\n");
      return;
    }
    beast::get_lowest_layer(ws_).expires_never();  // the WebSocket's own timeouts from here on
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& response) {
      response.set(http::field::sec_websocket_protocol, kSubprotocol);
      response.set(http::field::server, "vpf bridge");
    }));
    ws_.async_accept(request_, [self = shared_from_this()](beast::error_code error) {
      if (error) return;
      self->peer_ = self->peer_name();
      log_info("client " + self->peer_ + " connected");
      self->open_ = true;
      self->server_.session_ready(self);
      self->read_next();
    });
  }

  std::string peer_name() {
    beast::error_code error;
    const tcp::endpoint peer = beast::get_lowest_layer(ws_).socket().remote_endpoint(error);
    return error ? "?" : peer.address().to_string() + ":" + std::to_string(peer.port());
  }

  void reject(http::status status, const std::string& body) {
    log_debug("refused a client (" + std::to_string(static_cast<int>(status)) +
              "): " + body.substr(0, body.find('\n')));
    auto response = std::make_shared<http::response<http::string_body>>(status, request_.version());
    response->set(http::field::content_type, "text/plain");
    response->keep_alive(false);
    response->body() = body;
    response->prepare_payload();
    http::async_write(ws_.next_layer(), *response, [self = shared_from_this(), response](beast::error_code, size_t) {
      beast::error_code ignored;
      beast::get_lowest_layer(self->ws_).socket().shutdown(tcp::socket::shutdown_send, ignored);
    });
  }

  void read_next() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code error, size_t) { self->on_read(error); });
  }

  void on_read(beast::error_code error) {
    if (error) {  // closed by the client, or the connection broke
      log_info("client " + peer_ + " disconnected (" + error.message() + ")");
      open_ = false;
      server_.session_closed(this);
      return;
    }
    if (ws_.got_text()) handle_request(beast::buffers_to_string(buffer_.data()));
    buffer_.consume(buffer_.size());
    read_next();
  }

  void handle_request(const std::string& text) {
    ClientRequest request;
    try {
      request = parse_client_request(text);
    } catch (const std::invalid_argument& e) {
      send_text(status_json(StatusLevel::error, std::string("vpf bridge: ") + e.what()));
      return;
    }
    if (auto* subscribe = std::get_if<SubscribeRequest>(&request)) {
      for (const Subscription& s : subscribe->subscriptions) add_subscription(s);
    } else if (auto* unsubscribe = std::get_if<UnsubscribeRequest>(&request)) {
      for (uint32_t id : unsubscribe->subscription_ids) remove_subscription(id);
    } else {
      send_text(status_json(StatusLevel::warning,
                            "vpf bridge: '" + std::get<OtherRequest>(request).op + "' is not supported"));
    }
  }

  void add_subscription(const Subscription& s) {
    std::string problem;
    if (!server_.has_channel(s.channel_id)) problem = "no channel " + std::to_string(s.channel_id);
    std::lock_guard lock(subscriptions_mutex_);
    for (const auto& [channel, id] : subscription_by_channel_) {
      if (id == s.id) problem = "subscription id " + std::to_string(s.id) + " is in use";
      if (channel == s.channel_id) problem = "channel " + std::to_string(s.channel_id) + " is subscribed already";
    }
    if (!problem.empty()) {
      send_text(status_json(StatusLevel::error, "vpf bridge: cannot subscribe: " + problem));
      return;
    }
    subscription_by_channel_[s.channel_id] = s.id;
    log_debug("client " + peer_ + " subscribed to channel " + std::to_string(s.channel_id));
  }

  void remove_subscription(uint32_t subscription_id) {
    std::lock_guard lock(subscriptions_mutex_);
    for (auto it = subscription_by_channel_.begin(); it != subscription_by_channel_.end(); ++it)
      if (it->second == subscription_id) {
        subscription_by_channel_.erase(it);
        return;
      }
    send_text(status_json(StatusLevel::warning,
                          "vpf bridge: no subscription " + std::to_string(subscription_id) + " to end"));
  }

  // Frames are queued and written one at a time on the I/O thread.
  void post(Frame frame, bool droppable) {
    net::post(ws_.get_executor(), [self = shared_from_this(), frame = std::move(frame), droppable]() mutable {
      self->enqueue(std::move(frame), droppable);
    });
  }
  void enqueue(Frame frame, bool droppable) {
    if (!open_) return;
    if (droppable && queued_bytes_ + frame.size() > server_.options().client_queue_bytes) {
      if (server_.dropped.fetch_add(1) == 0)
        log_warning("client " + peer_ + " reads more slowly than the data comes: dropping messages (counted)");
      return;
    }
    if (frame.binary) server_.sent.fetch_add(1);
    queued_bytes_ += frame.size();
    queue_.push_back(std::move(frame));
    if (queue_.size() == 1) write_front();
  }
  void write_front() {
    const Frame& frame = queue_.front();
    ws_.binary(frame.binary);
    auto done = [self = shared_from_this()](beast::error_code error, size_t) { self->on_written(error); };
    if (frame.binary) {
      const std::array<net::const_buffer, 2> buffers{net::buffer(frame.header),
                                                     net::buffer(frame.payload->data(), frame.payload->size())};
      ws_.async_write(buffers, std::move(done));
    } else {
      ws_.async_write(net::buffer(*frame.text), std::move(done));
    }
  }
  void on_written(beast::error_code error) {
    queued_bytes_ -= queue_.front().size();
    queue_.pop_front();
    if (error) {
      queue_.clear();
      queued_bytes_ = 0;
      return;  // the read side sees the broken connection and ends the session
    }
    if (!queue_.empty()) write_front();
  }

  websocket::stream<beast::tcp_stream> ws_;
  FoxgloveServer::Impl& server_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
  bool open_ = false;  // I/O thread only, as are the queue and its size
  std::string peer_ = "?";
  std::deque<Frame> queue_;
  size_t queued_bytes_ = 0;
  mutable std::mutex subscriptions_mutex_;
  std::map<uint32_t, uint32_t> subscription_by_channel_;  // channel id -> the client's subscription id
};

FoxgloveServer::Impl::Impl(const ServerOptions& options)
    : options_(options), work_(net::make_work_guard(io_)), acceptor_(io_) {
  const std::string where = options.address + ":" + std::to_string(options.port);
  try {
    const tcp::endpoint endpoint(net::ip::make_address(options.address), options.port);
    acceptor_.open(endpoint.protocol());
    acceptor_.set_option(net::socket_base::reuse_address(true));
    acceptor_.bind(endpoint);
    acceptor_.listen(net::socket_base::max_listen_connections);
    port_ = acceptor_.local_endpoint().port();
  } catch (const std::exception& e) {
    throw InputError("cannot serve WebSocket clients at " + where + ": " + e.what());
  }
  session_id_ = std::to_string(wall_clock_ns());
  accept_next();
  io_thread_ = std::thread([this] {
    io_.run();
    io_done_.set_value();
  });
}

FoxgloveServer::Impl::~Impl() {
  net::post(io_, [this] {
    beast::error_code ignored;
    acceptor_.close(ignored);
  });
  {
    std::lock_guard lock(sessions_mutex_);
    for (auto& session : sessions_) session->close();
  }
  work_.reset();
  // Close handshakes get a moment; a client that does not answer is cut off.
  if (io_done_.get_future().wait_for(std::chrono::seconds(1)) != std::future_status::ready) io_.stop();
  io_thread_.join();
}

void FoxgloveServer::Impl::accept_next() {
  acceptor_.async_accept([this](beast::error_code error, tcp::socket socket) {
    if (error == net::error::operation_aborted || !acceptor_.is_open()) return;
    if (!error) std::make_shared<Session>(std::move(socket), *this)->start();
    accept_next();
  });
}

void FoxgloveServer::Impl::session_ready(const std::shared_ptr<Session>& session) {
  std::lock_guard channels_lock(channels_mutex_);
  {
    std::lock_guard lock(sessions_mutex_);
    sessions_.push_back(session);
  }
  connected_.fetch_add(1);
  session->send_text(server_info_json(options_.name, session_id_));
  if (!channels_.empty()) session->send_text(advertise_json(channels_));
}

void FoxgloveServer::Impl::session_closed(const Session* session) {
  std::lock_guard lock(sessions_mutex_);
  std::erase_if(sessions_, [&](const std::shared_ptr<Session>& s) { return s.get() == session; });
}

uint32_t FoxgloveServer::Impl::add_channel(ChannelInfo channel) {
  std::lock_guard channels_lock(channels_mutex_);
  channel.id = static_cast<uint32_t>(channels_.size() + 1);
  channels_.push_back(channel);
  std::lock_guard lock(sessions_mutex_);
  for (auto& session : sessions_) session->send_text(advertise_json({channel}));
  return channel.id;
}

bool FoxgloveServer::Impl::has_channel(uint32_t channel_id) const {
  std::lock_guard lock(channels_mutex_);
  return channel_id >= 1 && channel_id <= channels_.size();
}

bool FoxgloveServer::Impl::has_subscribers(uint32_t channel_id) const {
  std::lock_guard lock(sessions_mutex_);
  for (const auto& session : sessions_)
    if (session->subscription_for(channel_id)) return true;
  return false;
}

void FoxgloveServer::Impl::publish(uint32_t channel_id, uint64_t timestamp_ns, const uint8_t* data, size_t size) {
  std::shared_ptr<const std::vector<uint8_t>> payload;  // made once, for the first subscriber
  std::lock_guard lock(sessions_mutex_);
  for (const auto& session : sessions_) {
    const std::optional<uint32_t> subscription = session->subscription_for(channel_id);
    if (!subscription) continue;
    if (!payload) payload = std::make_shared<const std::vector<uint8_t>>(data, data + size);
    session->send_message(*subscription, timestamp_ns, payload);
  }
}

ServerStats FoxgloveServer::Impl::stats() const {
  ServerStats s;
  s.clients_connected = connected_.load();
  {
    std::lock_guard lock(sessions_mutex_);
    s.clients_now = sessions_.size();
  }
  s.messages_sent = sent.load();
  s.messages_dropped = dropped.load();
  return s;
}

FoxgloveServer::FoxgloveServer(const ServerOptions& options) : impl_(std::make_unique<Impl>(options)) {}
FoxgloveServer::~FoxgloveServer() = default;
uint16_t FoxgloveServer::port() const { return impl_->port(); }
uint32_t FoxgloveServer::add_channel(ChannelInfo channel) { return impl_->add_channel(std::move(channel)); }
bool FoxgloveServer::has_subscribers(uint32_t channel_id) const { return impl_->has_subscribers(channel_id); }
void FoxgloveServer::publish(uint32_t channel_id, uint64_t timestamp_ns, const uint8_t* data, size_t size) {
  impl_->publish(channel_id, timestamp_ns, data, size);
}
ServerStats FoxgloveServer::stats() const { return impl_->stats(); }

}  // namespace vpf::foxglove
