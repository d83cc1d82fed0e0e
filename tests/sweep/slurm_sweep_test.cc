// A real single-node Slurm (munged + slurmctld + slurmd, every file in a temp folder, as root;
// see shared/notes/SLURM-SINGLE-NODE.md): `haptex sweep submit --slurm` runs a small sweep as 3
// array tasks (split into two array jobs by --array-limit 2) plus a merge job, and the merged
// summary.csv is byte-identical to the same sweep run locally. The daemons are stopped at the
// end, also when the test fails; they also get SIGTERM if this process dies (PR_SET_PDEATHSIG).
#include "sweep_support.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <nlohmann/json.hpp>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <fstream>

namespace haptex::test {
namespace {

namespace fs = std::filesystem;

std::string which(const std::string& program) {
  const CommandResult r = run_command("command -v " + program);
  std::string out = r.output;
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return r.exit_code == 0 ? out : "";
}

// A loopback TCP port nobody listens on right now.
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof(addr);
  int port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0)
    port = ntohs(addr.sin_port);
  ::close(fd);
  return port;
}

// The daemons of one single-node cluster; stopped by the destructor.
class SingleNodeSlurm {
 public:
  explicit SingleNodeSlurm(std::string dir) : dir_(std::move(dir)) {}
  ~SingleNodeSlurm() { stop(); }
  SingleNodeSlurm(const SingleNodeSlurm&) = delete;
  SingleNodeSlurm& operator=(const SingleNodeSlurm&) = delete;

  const std::string& conf() const { return conf_; }
  std::string log_tails() const {
    std::string out;
    for (const char* f : {"slurmctld.log", "slurmd.log", "munged.log"}) {
      std::string text = read_file(dir_ + "/" + f);
      if (text.size() > 3000) text = text.substr(text.size() - 3000);
      out += std::string("---- ") + f + "\n" + text + "\n";
    }
    return out;
  }

  // Starts munged, slurmctld and slurmd; false (with `why`) when the node does not come up.
  bool start(std::string& why) {
    for (const char* sub : {"state", "spool", "run"}) fs::create_directories(dir_ + "/" + sub);
    const CommandResult key = run_command("mungekey -c -f -k " + quote(dir_ + "/munge.key"));
    if (key.exit_code != 0) {
      why = "mungekey: " + key.output;
      return false;
    }
    ::chmod((dir_ + "/munge.key").c_str(), 0600);
    ::chmod(dir_.c_str(), 0700);
    start_daemon({which("munged"), "-F", "--force", "--key-file=" + dir_ + "/munge.key",
                  "--socket=" + dir_ + "/munge.socket.2", "--pid-file=" + dir_ + "/munged.pid",
                  "--log-file=" + dir_ + "/munged.log", "--seed-file=" + dir_ + "/munge.seed"},
                 dir_ + "/munged.out");
    if (!wait_until([&] { return fs::exists(dir_ + "/munge.socket.2"); }, 10)) {
      why = "munged did not create its socket";
      return false;
    }
    const long cpus = ::sysconf(_SC_NPROCESSORS_ONLN);
    const int ctl_port = free_port();
    int d_port = free_port();
    while (d_port == ctl_port) d_port = free_port();
    conf_ = dir_ + "/slurm.conf";
    std::ofstream c(conf_);
    c << "ClusterName=haptextest\n"
      << "SlurmctldHost=localhost(127.0.0.1)\n"
      << "SlurmUser=root\nSlurmdUser=root\n"
      << "AuthType=auth/munge\nAuthInfo=socket=" << dir_ << "/munge.socket.2\nCredType=cred/munge\n"
      << "StateSaveLocation=" << dir_ << "/state\nSlurmdSpoolDir=" << dir_ << "/spool\n"
      << "SlurmctldPidFile=" << dir_ << "/run/slurmctld.pid\nSlurmdPidFile=" << dir_ << "/run/slurmd.pid\n"
      << "SlurmctldLogFile=" << dir_ << "/slurmctld.log\nSlurmdLogFile=" << dir_ << "/slurmd.log\n"
      << "SlurmctldPort=" << ctl_port << "\nSlurmdPort=" << d_port << "\n"
      << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
      << "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
      << "JobCompType=jobcomp/none\nMpiDefault=none\nSwitchType=switch/none\nMailProg=/bin/true\n"
      << "SchedulerType=sched/backfill\nSchedulerParameters=bf_interval=1\n"
      << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\nReturnToService=2\n"
      << "NodeName=localhost NodeAddr=127.0.0.1 CPUs=" << cpus << " RealMemory=1000 State=UNKNOWN\n"
      << "PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n";
    c.close();
    ::setenv("SLURM_CONF", conf_.c_str(), 1);
    start_daemon({which("slurmctld"), "-D", "-f", conf_}, dir_ + "/slurmctld.out");
    start_daemon({which("slurmd"), "-D", "-f", conf_, "-N", "localhost"}, dir_ + "/slurmd.out");
    if (!wait_until([&] { return run_command("sinfo -h -o %t").output.find("idle") != std::string::npos; }, 30)) {
      why = "the node did not become idle: " + run_command("sinfo").output;
      return false;
    }
    return true;
  }

  void stop() {
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) ::kill(*it, SIGTERM);
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) {
      if (wait_for(*it, 10) < 0) {
        ::kill(*it, SIGKILL);
        wait_for(*it, 5);
      }
    }
    pids_.clear();
    ::unsetenv("SLURM_CONF");
  }

 private:
  template <typename F>
  static bool wait_until(F done, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return done();
  }

  void start_daemon(const std::vector<std::string>& argv, const std::string& log) {
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent) ::_exit(1);
      ::setpgid(0, 0);
      std::FILE* f = std::freopen(log.c_str(), "w", stdout);
      if (f) ::dup2(STDOUT_FILENO, STDERR_FILENO);
      std::vector<char*> args;
      for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    pids_.push_back(pid);
  }

  std::string dir_;
  std::string conf_;
  std::vector<pid_t> pids_;
};

TEST(SlurmSweep, ArrayJobPlusMergeJobGiveTheSameSummaryAsALocalRun) {
  for (const char* program : {"munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo"}) {
    if (which(program).empty()) {
      GTEST_SKIP() << "\n\n*** SKIPPED: '" << program << "' is not installed, so the real Slurm test cannot run.\n"
                   << "*** Install slurmctld slurmd slurm-client munge (tools/setup does, from tools/deps.txt).\n\n";
    }
  }
  if (::geteuid() != 0) GTEST_SKIP() << "\n\n*** SKIPPED: the single-node Slurm test runs its daemons as root.\n\n";

  TempDir tmp("slurm");
  SingleNodeSlurm slurm(tmp / "cluster");
  fs::create_directories(tmp / "cluster");
  std::string why;
  ASSERT_TRUE(slurm.start(why)) << why << "\n" << slurm.log_tails();

  // The same sweep, locally, while the cluster is there.
  const std::string local = tmp / "local", remote = tmp / "slurm_sweep";
  for (const std::string& d : {local, remote}) {
    const CommandResult r = haptex("sweep plan " + quote(kSweepData + "/slurm.yaml") + " --out " + quote(d));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  CommandResult r = haptex("sweep submit " + quote(remote) + " --slurm --points-per-task 2 --cpus-per-task 1 --array-limit 2");
  ASSERT_EQ(r.exit_code, 0) << r.output << slurm.log_tails();
  EXPECT_NE(r.output.find("6 points in 3 array tasks (2 array jobs)"), std::string::npos) << r.output;
  const nlohmann::json jobs = nlohmann::json::parse(read_file(remote + "/slurm/jobs.json"));
  ASSERT_EQ(jobs["array_jobs"].size(), 2u);  // split at --array-limit: tasks 0-1, then task 2
  std::string job_list = jobs["merge_job"].get<std::string>();
  for (const auto& id : jobs["array_jobs"]) job_list += "," + id.get<std::string>();

  r = haptex("sweep run " + quote(local) + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = haptex("sweep merge " + quote(local));
  ASSERT_EQ(r.exit_code, 0) << r.output;

  // Wait for the array and the merge job to leave the queue.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  std::string queue;
  for (;;) {
    queue = run_command("squeue -h -o '%i %T %r' -j " + job_list).output;
    if (queue.find_first_not_of(" \n") == std::string::npos) break;
    if (queue.find("DependencyNeverSatisfied") != std::string::npos) break;
    if (std::chrono::steady_clock::now() > give_up) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  std::string logs;
  for (const auto& e : fs::directory_iterator(remote + "/slurm/logs"))
    logs += "---- " + e.path().filename().string() + "\n" + read_file(e.path().string());
  ASSERT_EQ(queue.find_first_not_of(" \n"), std::string::npos)
      << "jobs still queued:\n" << queue << logs << slurm.log_tails();

  ASSERT_TRUE(fs::exists(remote + "/summary.csv")) << logs << slurm.log_tails();
  EXPECT_EQ(read_file(remote + "/summary.csv"), read_file(local + "/summary.csv"));
  // Each of the 3 tasks ran its shard: 2 points each, and one merge log.
  size_t task_logs = 0, merge_logs = 0;
  for (const auto& e : fs::directory_iterator(remote + "/slurm/logs")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("task-", 0) == 0) {
      ++task_logs;
      EXPECT_NE(read_file(e.path().string()).find("2 ok, 0 failed of 2 points"), std::string::npos)
          << name << ":\n" << read_file(e.path().string());
    }
    if (name.rfind("merge-", 0) == 0) ++merge_logs;
  }
  EXPECT_EQ(task_logs, 3u) << logs;
  EXPECT_EQ(merge_logs, 1u) << logs;
}

}  // namespace
}  // namespace haptex::test
