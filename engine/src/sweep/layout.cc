#include "sweep/layout.h"

#include "core/errors.h"
#include "sweep/text.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace haptex::sweep {

namespace fs = std::filesystem;

std::string point_record_json(const PointRecord& r) {
  nlohmann::json j;
  j["id"] = r.id;
  j["seed"] = r.seed;
  j["set"] = r.overrides;
  j["status"] = r.status;
  j["termination_reason"] = r.termination_reason;
  j["exit_code"] = r.exit_code ? nlohmann::json(*r.exit_code) : nlohmann::json(nullptr);
  j["signal"] = r.signal ? nlohmann::json(*r.signal) : nlohmann::json(nullptr);
  j["time_limit_exceeded"] = r.time_limit_exceeded;
  j["wall_time_s"] = r.wall_time_s;
  j["host"] = r.host;
  if (!r.detail.empty()) j["detail"] = r.detail;
  return j.dump(2) + "\n";
}

PointRecord parse_point_record(const std::string& text, const std::string& name_for_messages) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    PointRecord r;
    r.id = j.at("id").get<uint64_t>();
    r.seed = j.at("seed").get<uint64_t>();
    r.overrides = j.at("set").get<std::vector<std::string>>();
    r.status = j.at("status").get<std::string>();
    r.termination_reason = j.at("termination_reason").get<std::string>();
    if (!j.at("exit_code").is_null()) r.exit_code = j.at("exit_code").get<int>();
    if (!j.at("signal").is_null()) r.signal = j.at("signal").get<int>();
    r.time_limit_exceeded = j.at("time_limit_exceeded").get<bool>();
    r.wall_time_s = j.at("wall_time_s").get<double>();
    r.host = j.at("host").get<std::string>();
    if (j.contains("detail")) r.detail = j.at("detail").get<std::string>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name_for_messages + ": not a readable point record: " + e.what());
  }
}

bool point_done(const SweepDir& dir, uint64_t id) {
  std::error_code ec;
  return fs::is_directory(dir.point_dir(id), ec);
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "': " + std::strerror(errno));
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError("cannot write '" + temporary + "': " + std::strerror(errno));
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(temporary.c_str());
      throw InputError("cannot write '" + temporary + "': " + std::strerror(err));
    }
    done += static_cast<size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temporary.c_str());
    throw InputError("cannot rename '" + temporary + "' to '" + path + "': " + std::strerror(err));
  }
}

PointsListing list_points(const SweepDir& dir) {
  PointsListing listing;
  std::error_code ec;
  for (fs::directory_iterator it(dir.points_dir(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const size_t tmp = name.find(".tmp-");
    if (const auto id = parse_unsigned(name); id && std::to_string(*id) == name && it->is_directory()) {
      listing.finished.push_back(*id);
    } else if (const auto tid = tmp == std::string::npos ? std::nullopt : parse_unsigned(name.substr(0, tmp));
               tid && it->is_directory()) {
      listing.temporaries[*tid].push_back(it->path().string());
    } else {
      listing.strangers.push_back(name);
    }
  }
  std::sort(listing.finished.begin(), listing.finished.end());
  std::sort(listing.strangers.begin(), listing.strangers.end());
  return listing;
}

std::optional<PointLock> PointLock::try_acquire(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError("cannot open lock file '" + path + "': " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return std::nullopt;
  }
  return PointLock(fd);
}

PointLock& PointLock::operator=(PointLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

PointLock::~PointLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace haptex::sweep
