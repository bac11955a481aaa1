// A real single-node Slurm cluster for a test: munged, slurmctld and slurmd (Debian's munge and
// slurm-wlm) on loopback only, every file of theirs (key, configuration, state, spool, logs, pid
// files) in a temporary folder. Slurm's client commands find it through SLURM_CONF, which Start
// sets for this process and the processes it starts. The destructor stops each daemon by the pid
// in its own pid file and waits for it to go, so a failing test leaves nothing running.
#ifndef INGRESS_TESTS_SUPPORT_LOCAL_SLURM_H_
#define INGRESS_TESTS_SUPPORT_LOCAL_SLURM_H_

#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/temp_dir.h"

namespace ingress::testing {

class LocalSlurm {
 public:
  LocalSlurm() = default;
  LocalSlurm(const LocalSlurm&) = delete;
  LocalSlurm& operator=(const LocalSlurm&) = delete;
  ~LocalSlurm() { Stop(); }

  // Starts the three daemons and waits until the node is idle. Returns "" or what went wrong
  // (with the daemons' log tails).
  std::string Start(int cpus, int memory_mb) {
    namespace fs = std::filesystem;
    const fs::path root = dir_.path();
    for (const char* sub : {"munge", "state", "spool", "log"}) fs::create_directories(root / sub);
    fs::permissions(root / "munge", fs::perms::owner_all);
    {
      std::random_device random;
      std::ofstream key(root / "munge" / "munge.key", std::ios::binary);
      for (int i = 0; i < 1024; ++i) key.put(static_cast<char>(random() & 0xff));
    }
    fs::permissions(root / "munge" / "munge.key", fs::perms::owner_read | fs::perms::owner_write);
    const std::string socket = (root / "munge" / "munge.socket").string();
    if (!Run("munged --force --socket=" + socket +
             " --key-file=" + (root / "munge/munge.key").string() +
             " --log-file=" + (root / "log/munged.log").string() + " --pid-file=" + Pid("munged") +
             " --seed-file=" + (root / "munge/munged.seed").string() + " --origin=127.0.0.1")) {
      return "munged did not start: " + Tail("munged.log");
    }
    pid_files_.push_back(Pid("munged"));

    const std::string user = UserName();
    const int controller_port = FreePort(), node_port = FreePort();
    std::ofstream conf(root / "slurm.conf");
    conf << "ClusterName=ingresstest\n"
         << "SlurmctldHost=" << HostName() << "(127.0.0.1)\n"
         << "SlurmctldPort=" << controller_port << "\nSlurmdPort=" << node_port << "\n"
         << "SlurmUser=" << user << "\nSlurmdUser=" << user << "\n"
         << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << socket << "\n"
         << "StateSaveLocation=" << (root / "state").string() << "\n"
         << "SlurmdSpoolDir=" << (root / "spool").string() << "\n"
         << "SlurmctldPidFile=" << Pid("slurmctld") << "\nSlurmdPidFile=" << Pid("slurmd") << "\n"
         << "SlurmctldLogFile=" << (root / "log/slurmctld.log").string() << "\n"
         << "SlurmdLogFile=" << (root / "log/slurmd.log").string() << "\n"
         << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
         << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core_Memory\n"
         << "SchedulerType=sched/backfill\nJobAcctGatherType=jobacct_gather/none\n"
         << "AccountingStorageType=accounting_storage/none\nMpiDefault=none\n"
         << "MailProg=/bin/true\nReturnToService=2\n"
         // Every daemon binds the loopback address it is given, not every interface.
         << "CommunicationParameters=NoCtldInAddrAny,NoInAddrAny\n"
         << "NodeName=ingress-node NodeHostname=" << HostName()
         << " NodeAddr=127.0.0.1 CPUs=" << cpus << " RealMemory=" << memory_mb << " State=UNKNOWN\n"
         << "PartitionName=local Nodes=ingress-node Default=YES MaxTime=INFINITE State=UP\n";
    conf.close();
    conf_ = (root / "slurm.conf").string();
    setenv("SLURM_CONF", conf_.c_str(), 1);
    if (!Run("slurmctld -i -f " + conf_))
      return "slurmctld did not start: " + Tail("slurmctld.log");
    pid_files_.push_back(Pid("slurmctld"));
    if (!Run("slurmd -f " + conf_ + " -N ingress-node")) {
      return "slurmd did not start: " + Tail("slurmd.log");
    }
    pid_files_.push_back(Pid("slurmd"));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      if (Output("sinfo -h -o %T") == "idle\n") return "";
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return "the node did not become idle in 60 s (sinfo: " + Output("sinfo -h -o %T") +
           "); slurmctld: " + Tail("slurmctld.log") + " slurmd: " + Tail("slurmd.log");
  }

  // Waits until job `id` has left the queue; false after `seconds`.
  bool WaitFor(const std::string& id, int seconds) const {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    while (std::chrono::steady_clock::now() < deadline) {
      if (Output("squeue -h -j " + id + " -o %i 2>/dev/null").empty()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    return false;
  }

  // The last lines of a daemon's log, for a failure message.
  std::string Tail(const std::string& log) const {
    return Output("tail -n 20 " + dir_.File("log/" + log) + " 2>&1");
  }

  // A command's standard output.
  static std::string Output(const std::string& command) {
    std::string out;
    if (FILE* pipe = popen(command.c_str(), "r")) {
      char buffer[256];
      while (fgets(buffer, sizeof(buffer), pipe) != nullptr) out += buffer;
      pclose(pipe);
    }
    return out;
  }

 private:
  std::string Pid(const std::string& daemon) const { return dir_.File(daemon + ".pid"); }

  static bool Run(const std::string& command) { return std::system(command.c_str()) == 0; }

  static std::string HostName() {
    char name[256] = {};
    gethostname(name, sizeof(name) - 1);
    std::string host = name;
    return host.substr(0, host.find('.'));
  }

  static std::string UserName() {
    const passwd* entry = getpwuid(getuid());
    return entry != nullptr ? entry->pw_name : "root";
  }

  // A TCP port on loopback that nothing listens on now (the kernel's choice).
  static int FreePort() {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = 0;
    socklen_t length = sizeof(address);
    int port = 0;
    if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 &&
        getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
      port = ntohs(address.sin_port);
    }
    close(fd);
    return port;
  }

  // Each daemon, last started first: SIGTERM by the pid in its pid file, then SIGKILL if it is
  // still there after 10 s.
  void Stop() {
    for (auto it = pid_files_.rbegin(); it != pid_files_.rend(); ++it) {
      std::ifstream in(*it);
      pid_t pid = 0;
      if (!(in >> pid) || pid <= 0) continue;
      kill(pid, SIGTERM);
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (kill(pid, 0) == 0 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
      if (kill(pid, 0) == 0) kill(pid, SIGKILL);
    }
    pid_files_.clear();
    if (!conf_.empty()) unsetenv("SLURM_CONF");
  }

  TempDir dir_;
  std::string conf_;
  std::vector<std::string> pid_files_;
};

}  // namespace ingress::testing

#endif  // INGRESS_TESTS_SUPPORT_LOCAL_SLURM_H_
