#include "exec/ur_connection.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

namespace nesy::exec {
namespace {

int milliseconds(double seconds) {
  return static_cast<int>(std::ceil(std::max(0.0, seconds) * 1000));
}

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

UrConnection::UrConnection(std::string arm, UrEndpoint endpoint, UrConnectionSettings settings)
    : arm_(std::move(arm)), endpoint_(std::move(endpoint)), settings_(settings) {}

UrConnection::~UrConnection() {
  close();
}

bool UrConnection::fail(std::string why) {
  {
    std::lock_guard lock(mutex_);
    error_ = fmt::format("{} arm ({}): {}", arm_, endpoint_.host, why);
  }
  close_fd(script_fd_);
  close_fd(rtde_fd_);
  return false;
}

bool UrConnection::connect_socket(int port, int& fd) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = ::getaddrinfo(endpoint_.host.c_str(), service.c_str(), &hints, &found); rc != 0)
    return fail(fmt::format("cannot resolve '{}': {}", endpoint_.host, ::gai_strerror(rc)));
  std::string last_error = "no address";
  for (addrinfo* a = found; a; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) {
      last_error = std::strerror(errno);
      continue;
    }
    // Non-blocking connect bounded by poll: a controller that is off never answers a SYN.
    int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc != 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      rc = ::poll(&p, 1, milliseconds(settings_.connect_timeout));
      if (rc == 0) {
        last_error = fmt::format("no answer within {:.1f} s", settings_.connect_timeout);
        rc = -1;
      } else if (rc > 0) {
        int err = 0;
        socklen_t len = sizeof err;
        ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
        rc = err == 0 ? 0 : -1;
        if (err != 0) last_error = std::strerror(err);
      } else {
        last_error = std::strerror(errno);
      }
    } else if (rc != 0) {
      last_error = std::strerror(errno);
    }
    if (rc == 0) break;
    close_fd(fd);
  }
  ::freeaddrinfo(found);
  if (fd < 0) return fail(fmt::format("cannot connect to port {}: {}", port, last_error));
  // Back to blocking for writes, bounded by SO_SNDTIMEO; reads always go through poll.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(settings_.send_timeout);
  tv.tv_usec = static_cast<suseconds_t>((settings_.send_timeout - static_cast<double>(tv.tv_sec)) * 1e6);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // a stopj must not wait for Nagle
  return true;
}

bool UrConnection::send_bytes(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;  // an error, or the send timeout
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

std::optional<rtde::Packet> UrConnection::read_packet(const char* expecting) {
  const auto deadline = DispatchClock::now() + std::chrono::duration_cast<DispatchClock::duration>(
                                                   std::chrono::duration<double>(settings_.read_timeout));
  while (true) {
    while (auto packet = decoder_.next()) {
      if (packet->is(rtde::PacketType::TextMessage)) continue;  // the controller's log lines
      return packet;
    }
    if (decoder_.failed()) {
      fail(fmt::format("RTDE stream broken while waiting for {}: {}", expecting, decoder_.error()));
      return std::nullopt;
    }
    const double left = std::chrono::duration<double>(deadline - DispatchClock::now()).count();
    pollfd p{rtde_fd_, POLLIN, 0};
    const int rc = left > 0 ? ::poll(&p, 1, milliseconds(left)) : 0;
    if (rc == 0) {
      fail(fmt::format("no {} within {:.1f} s", expecting, settings_.read_timeout));
      return std::nullopt;
    }
    if (rc < 0) {
      if (errno == EINTR) continue;
      fail(fmt::format("poll: {}", std::strerror(errno)));
      return std::nullopt;
    }
    char buf[4096];
    const ssize_t n = ::recv(rtde_fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n == 0) {
      fail(fmt::format("the controller closed the RTDE connection before {}", expecting));
      return std::nullopt;
    }
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) continue;
      fail(fmt::format("RTDE read: {}", std::strerror(errno)));
      return std::nullopt;
    }
    decoder_.feed(buf, static_cast<std::size_t>(n));
  }
}

bool UrConnection::handshake() {
  const auto request = [&](const rtde::Bytes& bytes, const char* what) {
    return send_bytes(rtde_fd_, bytes.data(), bytes.size()) || fail(fmt::format("cannot send {}", what));
  };
  if (!request(rtde::encode_protocol_version_request(), "the protocol version request")) return false;
  auto packet = read_packet("the protocol version reply");
  if (!packet) return false;
  const auto accepted = rtde::parse_protocol_version_reply(*packet);
  if (!accepted) return fail("protocol version reply: " + accepted.error);
  if (!*accepted) return fail(fmt::format("the controller refused RTDE protocol {}", rtde::kProtocolVersion));

  if (!request(rtde::encode_urcontrol_version_request(), "the controller version request")) return false;
  if (!(packet = read_packet("the controller version"))) return false;
  const auto version = rtde::parse_urcontrol_version_reply(*packet);
  if (!version) return fail("controller version reply: " + version.error);

  const std::vector<std::string> names = rtde::robot_state_variables();
  if (!request(rtde::encode_setup_outputs_request({settings_.rtde_frequency, names}), "the output setup")) return false;
  if (!(packet = read_packet("the output setup reply"))) return false;
  const auto setup = rtde::parse_setup_outputs_reply(*packet);
  if (!setup) return fail("output setup reply: " + setup.error);
  const auto recipe = rtde::make_recipe(names, *setup);
  if (!recipe) return fail("output setup: " + recipe.error);
  recipe_ = *recipe;

  if (!request(rtde::encode_start_request(), "the start request")) return false;
  if (!(packet = read_packet("the start reply"))) return false;
  const auto started = rtde::parse_accepted_reply(*packet, rtde::PacketType::ControlPackageStart);
  if (!started) return fail("start reply: " + started.error);
  if (!*started) return fail("the controller refused to start the RTDE stream");
  std::lock_guard lock(mutex_);
  version_ = *version;
  return true;
}

bool UrConnection::open() {
  close();
  {
    std::lock_guard lock(mutex_);
    lost_ = script_closed_ = false;
    lost_reason_.clear();
    lost_time_.reset();
    error_.clear();
    latest_.reset();
    queue_.clear();
    received_ = 0;
  }
  decoder_ = rtde::Decoder();
  if (!connect_socket(endpoint_.script_port, script_fd_) || !connect_socket(endpoint_.rtde_port, rtde_fd_))
    return false;
  if (!handshake()) return false;
  int pipe_fds[2] = {-1, -1};
  if (::pipe2(pipe_fds, O_NONBLOCK | O_CLOEXEC) != 0) return fail(std::string("pipe: ") + std::strerror(errno));
  wake_read_ = pipe_fds[0];
  wake_write_ = pipe_fds[1];
  stopping_ = false;
  {
    std::lock_guard lock(mutex_);
    open_ = true;
  }
  reader_ = std::thread([this] { reader(); });
  return true;
}

void UrConnection::close() {
  stopping_ = true;
  if (wake_write_ >= 0) {
    const char c = 1;
    [[maybe_unused]] const auto n = ::write(wake_write_, &c, 1);
  }
  if (reader_.joinable()) reader_.join();
  std::lock_guard send_lock(send_mutex_);
  close_fd(script_fd_);
  close_fd(rtde_fd_);
  close_fd(wake_read_);
  close_fd(wake_write_);
  std::lock_guard lock(mutex_);
  open_ = false;
}

void UrConnection::mark_lost(std::string why, bool script_link) {
  std::lock_guard lock(mutex_);
  script_closed_ = script_closed_ || script_link;
  if (lost_) return;
  lost_ = true;
  lost_reason_ = fmt::format("{} arm: {}", arm_, why);
  lost_time_ = DispatchClock::now();
}

void UrConnection::handle_packet(const rtde::Packet& packet) {
  if (!packet.is(rtde::PacketType::DataPackage)) return;  // text messages, late replies
  const auto id = rtde::data_package_recipe_id(packet);
  if (!id || *id != recipe_.id) return;
  const auto data = rtde::parse_data_package(packet, recipe_);
  if (!data) return mark_lost("malformed RTDE data package: " + data.error);
  const auto state = rtde::robot_state(*data, recipe_);
  if (!state) return mark_lost("RTDE data package without the robot state: " + state.error);
  StampedState stamped{*state, DispatchClock::now()};
  std::lock_guard lock(mutex_);
  latest_ = stamped;
  queue_.push_back(stamped);
  while (queue_.size() > settings_.max_queued_states) queue_.pop_front();
  ++received_;
}

void UrConnection::reader() {
  char buf[65536];
  while (!stopping_) {
    pollfd fds[3] = {{wake_read_, POLLIN, 0}, {rtde_fd_, POLLIN, 0}, {script_fd_, POLLIN, 0}};
    {
      // After a loss nothing more comes from a broken side; the script side is still watched
      // for its EOF (stop() uses it while it is open).
      std::lock_guard lock(mutex_);
      if (lost_) fds[1].fd = -1;
      if (script_closed_) fds[2].fd = -1;
    }
    const int rc = ::poll(fds, 3, 100);
    if (rc < 0 && errno != EINTR) {
      mark_lost(std::string("poll: ") + std::strerror(errno));
      continue;
    }
    if (stopping_) return;
    if (fds[1].revents & (POLLIN | POLLHUP | POLLERR)) {
      const ssize_t n = ::recv(rtde_fd_, buf, sizeof buf, MSG_DONTWAIT);
      if (n == 0) {
        mark_lost("the controller closed the RTDE connection");
      } else if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        mark_lost(std::string("RTDE read: ") + std::strerror(errno));
      } else if (n > 0) {
        decoder_.feed(buf, static_cast<std::size_t>(n));
        while (auto packet = decoder_.next()) handle_packet(*packet);
        if (decoder_.failed()) mark_lost("RTDE stream broken: " + decoder_.error());
      }
    }
    if (fds[2].revents & (POLLIN | POLLHUP | POLLERR)) {
      // A real secondary interface streams robot messages; nobody reads them here, but they
      // must not fill the socket buffer. EOF is the script link gone.
      const ssize_t n = ::recv(script_fd_, buf, sizeof buf, MSG_DONTWAIT);
      if (n == 0) {
        mark_lost("the controller closed the script connection", true);
      } else if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        mark_lost(std::string("script connection: ") + std::strerror(errno), true);
      }
    }
  }
}

bool UrConnection::write_script(const std::string& text, bool even_if_lost) {
  std::lock_guard send_lock(send_mutex_);
  {
    std::lock_guard lock(mutex_);
    if (!open_ || script_closed_ || (lost_ && !even_if_lost) || script_fd_ < 0) return false;
  }
  if (send_bytes(script_fd_, text.data(), text.size())) return true;
  mark_lost(fmt::format("sending a script failed: {}", std::strerror(errno)), true);
  return false;
}

bool UrConnection::send_script(const std::string& text) {
  return write_script(text, false);
}

bool UrConnection::stop(const UrScriptSettings& settings) {
  // Also when only the RTDE side broke: the script link may still carry a stop.
  return write_script(stop_command(settings), true);
}

bool UrConnection::is_open() const {
  std::lock_guard lock(mutex_);
  return open_;
}

bool UrConnection::connected() const {
  std::lock_guard lock(mutex_);
  return open_ && !lost_;
}

bool UrConnection::lost() const {
  std::lock_guard lock(mutex_);
  return lost_;
}

std::string UrConnection::lost_reason() const {
  std::lock_guard lock(mutex_);
  return lost_reason_;
}

std::optional<DispatchClock::time_point> UrConnection::lost_time() const {
  std::lock_guard lock(mutex_);
  return lost_time_;
}

std::string UrConnection::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

rtde::ControllerVersion UrConnection::controller_version() const {
  std::lock_guard lock(mutex_);
  return version_;
}

std::optional<StampedState> UrConnection::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

std::vector<StampedState> UrConnection::take_states() {
  std::lock_guard lock(mutex_);
  std::vector<StampedState> out(queue_.begin(), queue_.end());
  queue_.clear();
  return out;
}

std::uint64_t UrConnection::states_received() const {
  std::lock_guard lock(mutex_);
  return received_;
}

}  // namespace nesy::exec
