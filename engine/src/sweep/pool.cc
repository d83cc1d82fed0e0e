#include "sweep/pool.h"

#include "core/errors.h"
#include "sweep/layout.h"
#include "sweep/plan.h"
#include "sweep/process.h"
#include "sweep/text.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <optional>

namespace haptex::sweep {

int RunReport::exit_code() const {
  if (interrupted) return kExitInterrupted;
  return failed > 0 || busy > 0 ? kExitRunsFailed : kExitOk;
}

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// ---- signals: a self-pipe wakes the loop for SIGCHLD, SIGINT and SIGTERM ------------------------
int g_wake_write = -1;
volatile sig_atomic_t g_stop_signals = 0;
volatile sig_atomic_t g_last_stop_signal = 0;

void on_child(int) {
  const int saved = errno;
  const char byte = 'c';
  ssize_t ignored = ::write(g_wake_write, &byte, 1);
  (void)ignored;
  errno = saved;
}

void on_stop(int sig) {
  g_stop_signals = g_stop_signals + 1;
  g_last_stop_signal = sig;
  on_child(sig);
}

class SignalScope {
 public:
  SignalScope() {
    if (::pipe2(fds_, O_CLOEXEC | O_NONBLOCK) != 0)
      throw InputError(std::string("sweep run: pipe: ") + std::strerror(errno));
    g_wake_write = fds_[1];
    g_stop_signals = 0;
    g_last_stop_signal = 0;
    install(SIGCHLD, on_child, SA_RESTART | SA_NOCLDSTOP, &old_chld_);
    install(SIGINT, on_stop, SA_RESTART, &old_int_);
    install(SIGTERM, on_stop, SA_RESTART, &old_term_);
  }
  ~SignalScope() {
    ::sigaction(SIGCHLD, &old_chld_, nullptr);
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
    g_wake_write = -1;
    ::close(fds_[0]);
    ::close(fds_[1]);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

  // Sleeps until a signal arrives or `timeout_ms` passes, then drains the pipe.
  void wait(int timeout_ms) const {
    pollfd p{fds_[0], POLLIN, 0};
    ::poll(&p, 1, std::max(0, timeout_ms));
    char buffer[256];
    while (::read(fds_[0], buffer, sizeof(buffer)) > 0) {
    }
  }

 private:
  static void install(int sig, void (*handler)(int), int flags, struct sigaction* old) {
    struct sigaction sa {};
    sa.sa_handler = handler;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = flags;
    ::sigaction(sig, &sa, old);
  }
  int fds_[2] = {-1, -1};
  struct sigaction old_chld_ {}, old_int_ {}, old_term_ {};
};

std::string host_name() {
  char name[256] = {};
  if (::gethostname(name, sizeof(name) - 1) != 0) return "unknown";
  return name;
}

std::string exit_code_meaning(int code) {
  switch (code) {
    case kExitOk: return "ok";
    case kExitRunsFailed: return "the run failed";
    case kExitUsage: return "usage error";
    case kExitInvalidConfig: return "invalid experiment or config";
    case kExitMissingInput: return "missing or unloadable input";
    case kExitInterrupted: return "interrupted";
    case 127: return "cannot execute haptex";
    default: return "unexpected exit code";
  }
}

// The last `lines` lines of a file (of its last 4 kB).
std::string tail_of(const std::string& path, size_t lines) {
  std::string text;
  try {
    text = read_text_file(path);
  } catch (const HaptexError&) {
    return "";
  }
  if (text.size() > 4096) text = text.substr(text.size() - 4096);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  size_t start = text.size();  // ends at the index of the newline before the kept lines
  for (size_t n = 0; n < lines && start > 0; ++n) {
    const size_t nl = text.rfind('\n', start - 1);
    if (nl == std::string::npos) return text;
    start = nl;
  }
  return start == text.size() ? text : text.substr(start + 1);
}

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long total = std::lround(s);
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof(text), "%ldh%02ldm", total / 3600, (total / 60) % 60);
  else if (total >= 60)
    std::snprintf(text, sizeof(text), "%ldm%02lds", total / 60, total % 60);
  else
    std::snprintf(text, sizeof(text), "%lds", total);
  return text;
}

struct Running {
  const Point* point = nullptr;
  pid_t pid = -1;
  std::string temp;
  std::optional<PointLock> lock;  // held while the point runs
  Clock::time_point start;
  Clock::time_point deadline;
  std::optional<Clock::time_point> kill_at;  // SIGKILL after this (a TERM/INT was sent)
  bool time_limit_hit = false;
};

class Pool {
 public:
  Pool(const std::string& dir, const RunOptions& options) : options_(options) {
    dir_.root = dir;
    plan_ = parse_plan_json(read_text_file(dir_.plan_file()), dir_.plan_file());
    jobs_ = options.jobs > 0 ? options.jobs : usable_cpus();
    host_ = host_name();
    tty_ = options.progress == Progress::line ||
           (options.progress == Progress::automatic && ::isatty(STDERR_FILENO) != 0);
    log_mode_ = options.progress == Progress::log || (options.progress == Progress::automatic && !tty_);
  }

  RunReport run() {
    const auto started = Clock::now();
    std::error_code ec;
    fs::create_directories(dir_.points_dir(), ec);
    fs::create_directories(dir_.locks_dir(), ec);
    if (ec) throw InputError("cannot create '" + dir_.points_dir() + "': " + ec.message());

    const PointsListing listing = list_points(dir_);
    std::deque<const Point*> todo;
    for (const Point& p : plan_.points) {
      if (!options_.shard.contains(p.id)) continue;
      ++report_.in_shard;
      if (point_done(dir_, p.id)) {
        const PointRecord rec = read_record(p.id);
        if (rec.ok() || !options_.retry_failed) {
          ++report_.already_done;
          count(rec);
          remove_temporaries(listing, p.id);
          continue;
        }
      }
      todo.push_back(&p);
    }
    const size_t to_run = todo.size();
    std::fprintf(stderr, "sweep run: %s: shard %s: %zu points, %zu done before, %zu to run with %d job%s\n",
                 plan_.spec.name.c_str(), options_.shard.str().c_str(), report_.in_shard,
                 report_.already_done, to_run, jobs_, jobs_ == 1 ? "" : "s");

    SignalScope signals;
    bool stopping = false;
    int signals_seen = 0;
    auto next_log = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(options_.log_interval_s));
    for (;;) {
      while (!stopping && static_cast<int>(running_.size()) < jobs_ && !todo.empty()) {
        const Point* p = todo.front();
        todo.pop_front();
        launch(*p, listing);
      }
      if (running_.empty() && (stopping || todo.empty())) break;

      signals.wait(wait_ms(next_log));
      const auto now = Clock::now();

      if (g_stop_signals != signals_seen) {
        signals_seen = g_stop_signals;
        const int sig = g_last_stop_signal == SIGTERM ? SIGTERM : SIGINT;
        if (!stopping) {
          stopping = true;
          report_.interrupted = true;
          clear_line();
          std::fprintf(stderr, "sweep run: %s: stopping: waiting for %zu running point%s (again to kill them)\n",
                       signal_name(sig).c_str(), running_.size(), running_.size() == 1 ? "" : "s");
          for (Running& r : running_) {
            ::kill(r.pid, sig);
            if (!r.kill_at) r.kill_at = now + grace();
          }
        } else {
          for (Running& r : running_) ::kill(r.pid, SIGKILL);
        }
      }
      reap();
      for (Running& r : running_) {
        if (!r.kill_at && now >= r.deadline) {
          r.time_limit_hit = true;
          ::kill(r.pid, SIGTERM);
          r.kill_at = now + grace();
        } else if (r.kill_at && now >= *r.kill_at) {
          ::kill(r.pid, SIGKILL);
        }
      }
      if (tty_) {
        draw_line(started, todo.size());
      } else if (log_mode_ && now >= next_log) {
        std::fprintf(stderr, "sweep run: %s\n", status_text(started, todo.size()).c_str());
        next_log = now + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(options_.log_interval_s));
      }
    }
    clear_line();
    report_.wall_time_s = std::chrono::duration<double>(Clock::now() - started).count();
    std::fprintf(stderr, "sweep run: %s: shard %s: %zu ok, %zu failed of %zu points; %zu run now in %s%s%s\n",
                 plan_.spec.name.c_str(), options_.shard.str().c_str(), report_.ok, report_.failed,
                 report_.in_shard, report_.ran, format_duration(report_.wall_time_s).c_str(),
                 report_.busy ? (", " + std::to_string(report_.busy) + " busy in another process").c_str() : "",
                 report_.interrupted ? (", interrupted: " + std::to_string(report_.in_shard - report_.ok - report_.failed) + " left to run").c_str()
                                     : "");
    return report_;
  }

 private:
  Clock::duration grace() const {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.kill_grace_s));
  }

  int wait_ms(Clock::time_point next_log) const {
    auto until = Clock::now() + std::chrono::milliseconds(tty_ ? 250 : 1000);
    if (log_mode_) until = std::min(until, next_log);
    for (const Running& r : running_) until = std::min(until, r.kill_at ? *r.kill_at : r.deadline);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
    return static_cast<int>(std::clamp<long long>(ms + 1, 0, 1000));
  }

  PointRecord read_record(uint64_t id) const {
    const std::string path = dir_.point_record(id);
    return parse_point_record(read_text_file(path), path);
  }

  void count(const PointRecord& rec) {
    if (rec.ok())
      ++report_.ok;
    else
      ++report_.failed;
  }

  void remove_temporaries(const PointsListing& listing, uint64_t id) {
    const auto it = listing.temporaries.find(id);
    if (it == listing.temporaries.end()) return;
    const auto lock = PointLock::try_acquire(dir_.lock_file(id));
    if (!lock) return;  // someone is working on it right now
    for (const std::string& t : it->second) {
      std::error_code ec;
      fs::remove_all(t, ec);
    }
  }

  void launch(const Point& p, const PointsListing& listing) {
    std::optional<PointLock> lock = PointLock::try_acquire(dir_.lock_file(p.id));
    if (!lock) {
      ++report_.busy;
      return;
    }
    // Under the lock: the point may have been finished by another process in the meantime.
    if (point_done(dir_, p.id)) {
      const PointRecord rec = read_record(p.id);
      if (rec.ok() || !options_.retry_failed) {
        ++report_.already_done;
        count(rec);
        return;
      }
      std::error_code ec;
      fs::remove_all(dir_.point_dir(p.id), ec);  // --retry-failed: this one runs again
      if (ec) throw InputError("cannot remove '" + dir_.point_dir(p.id) + "': " + ec.message());
    }
    if (const auto it = listing.temporaries.find(p.id); it != listing.temporaries.end()) {
      for (const std::string& t : it->second) {
        std::error_code ec;
        fs::remove_all(t, ec);
      }
    }
    const std::string temp = dir_.temp_dir(p.id, ::getpid());
    std::error_code ec;
    fs::remove_all(temp, ec);
    fs::create_directories(temp, ec);
    if (ec) throw InputError("cannot create '" + temp + "': " + ec.message());

    if (!p.valid) {
      PointRecord rec = base_record(p);
      rec.status = "failed";
      rec.termination_reason = "invalid config: " + first_line(p.error);
      rec.detail = p.error;
      finish_record(p, temp, rec);
      return;
    }
    std::vector<std::string> argv = {"haptex", "run", plan_.spec.experiment_path, "--out", temp,
                                     "--seed", std::to_string(p.seed)};
    for (const std::string& s : p.overrides) {
      argv.push_back("--set");
      argv.push_back(s);
    }
    Running r;
    r.point = &p;
    r.temp = temp;
    r.lock = std::move(lock);
    r.start = Clock::now();
    r.deadline = r.start + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(plan_.spec.time_limit_s));
    r.pid = spawn_logged(options_.executable, argv, temp + "/run.log");
    running_.push_back(std::move(r));
  }

  PointRecord base_record(const Point& p) const {
    PointRecord rec;
    rec.id = p.id;
    rec.seed = p.seed;
    rec.overrides = p.overrides;
    rec.host = host_;
    return rec;
  }

  void reap() {
    for (size_t i = 0; i < running_.size();) {
      int status = 0;
      const pid_t got = ::waitpid(running_[i].pid, &status, WNOHANG);
      if (got == running_[i].pid || (got < 0 && errno == ECHILD)) {
        Running r = std::move(running_[i]);
        running_.erase(running_.begin() + static_cast<long>(i));
        finished(r, got == r.pid ? status : -1);
      } else {
        ++i;
      }
    }
  }

  void finished(Running& r, int wait_status) {
    const Point& p = *r.point;
    PointRecord rec = base_record(p);
    rec.wall_time_s = std::chrono::duration<double>(Clock::now() - r.start).count();
    const bool exited = wait_status >= 0 && WIFEXITED(wait_status);
    const bool signalled = wait_status >= 0 && WIFSIGNALED(wait_status);
    if (exited) rec.exit_code = WEXITSTATUS(wait_status);
    if (signalled) rec.signal = WTERMSIG(wait_status);

    std::string s_status, s_reason;
    bool have_summary = false;
    try {
      const nlohmann::json s = nlohmann::json::parse(read_text_file(r.temp + "/summary.json"));
      s_status = s.at("status").get<std::string>();
      s_reason = s.at("termination_reason").get<std::string>();
      have_summary = true;
    } catch (const std::exception&) {
    }
    const bool normal_end = exited && have_summary &&
                            ((*rec.exit_code == 0 && (s_status == "completed" || s_status == "terminated")) ||
                             (*rec.exit_code == 1 && s_status == "failed"));
    if ((report_.interrupted || g_stop_signals > 0) && !normal_end && !r.time_limit_hit) {
      // Stopped by our own interrupt: not a result. It runs again on resume.
      std::error_code ec;
      fs::remove_all(r.temp, ec);
      ++report_.discarded;
      return;
    }
    if (r.time_limit_hit) {
      rec.status = "failed";
      rec.time_limit_exceeded = true;
      rec.termination_reason = "time limit exceeded (" + format_number(plan_.spec.time_limit_s) + " s)";
    } else if (normal_end) {
      rec.status = s_status;
      rec.termination_reason = s_reason;
    } else if (signalled) {
      rec.status = "failed";
      rec.termination_reason =
          "crashed: killed by signal " + std::to_string(*rec.signal) + " (" + signal_name(*rec.signal) + ")";
    } else if (exited) {
      rec.status = "failed";
      rec.termination_reason = "exit code " + std::to_string(*rec.exit_code) + " (" +
                               exit_code_meaning(*rec.exit_code) + ")" +
                               (have_summary ? ": " + s_status + ", " + s_reason : std::string());
    } else {
      rec.status = "failed";
      rec.termination_reason = "lost: the child process could not be waited for";
    }
    if (!rec.ok()) rec.detail = tail_of(r.temp + "/run.log", 5);
    finish_record(p, r.temp, rec);
  }

  void finish_record(const Point& p, const std::string& temp, const PointRecord& rec) {
    write_text_atomically(temp + "/point.json", point_record_json(rec));
    if (::rename(temp.c_str(), dir_.point_dir(p.id).c_str()) != 0)
      throw InputError("cannot rename '" + temp + "' to '" + dir_.point_dir(p.id) + "': " + std::strerror(errno));
    ++report_.ran;
    count(rec);
    if (!rec.ok()) {
      clear_line();
      std::fprintf(stderr, "sweep run: point %llu failed: %s\n", static_cast<unsigned long long>(p.id),
                   rec.termination_reason.c_str());
    }
  }

  std::string status_text(Clock::time_point started, size_t waiting) const {
    const size_t finished = report_.ok + report_.failed;
    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
    const size_t left = waiting + running_.size();
    const double eta = report_.ran ? elapsed / static_cast<double>(report_.ran) * static_cast<double>(left) : NAN;
    char text[256];
    std::snprintf(text, sizeof(text), "%zu/%zu done, %zu failed, %zu running, ETA %s", finished,
                  report_.in_shard, report_.failed, running_.size(),
                  left == 0 ? "0s" : format_duration(eta).c_str());
    return text;
  }

  void draw_line(Clock::time_point started, size_t waiting) {
    std::fprintf(stderr, "\r\033[Ksweep: %s", status_text(started, waiting).c_str());
    std::fflush(stderr);
    line_drawn_ = true;
  }

  void clear_line() {
    if (line_drawn_) {
      std::fprintf(stderr, "\r\033[K");
      line_drawn_ = false;
    }
  }

  RunOptions options_;
  SweepDir dir_;
  Plan plan_;
  int jobs_ = 1;
  std::string host_;
  bool tty_ = false;
  bool log_mode_ = false;
  bool line_drawn_ = false;
  std::vector<Running> running_;
  RunReport report_;
};

}  // namespace

RunReport run_sweep(const std::string& dir, const RunOptions& options) {
  if (options.jobs < 0) throw UsageError("--jobs must be at least 1");
  Pool pool(dir, options);
  return pool.run();
}

}  // namespace haptex::sweep
