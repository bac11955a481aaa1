#include "tools/slurm_scripts.h"

#include <cassert>
#include <filesystem>
#include <sstream>

namespace ingress::tools {
namespace {

namespace fs = std::filesystem;

std::string In(const SlurmJob& job, const std::string& relative) {
  return (fs::path(job.out) / "slurm" / relative).string();
}

// Slurm's --time as [D-]HH:MM:SS.
std::string TimeLimit(int minutes) {
  const int days = minutes / (24 * 60), hours = (minutes / 60) % 24, rest = minutes % 60;
  std::ostringstream text;
  if (days > 0) text << days << "-";
  text << (hours < 10 ? "0" : "") << hours << ":" << (rest < 10 ? "0" : "") << rest << ":00";
  return text.str();
}

// A word for bash with every "{K}" replaced by the task's number: 'OUT/shards/'"$K".
std::string TaskWord(const std::string& word) {
  std::string out;
  std::size_t from = 0;
  for (std::size_t at; (at = word.find("{K}", from)) != std::string::npos; from = at + 3) {
    if (at > from) out += ShellQuote(word.substr(from, at - from));
    out += "\"$K\"";
  }
  if (from < word.size() || out.empty()) out += ShellQuote(word.substr(from));
  return out;
}

// The #SBATCH lines both jobs share, then the environment every command of theirs runs in.
void Header(const SlurmJob& job, std::ostringstream& s) {
  if (!job.partition.empty()) s << "#SBATCH --partition=" << job.partition << "\n";
  if (!job.account.empty()) s << "#SBATCH --account=" << job.account << "\n";
  for (const std::string& option : job.extra_options) s << "#SBATCH " << option << "\n";
}

void Environment(const SlurmJob& job, std::ostringstream& s) {
  s << "set -u\n"
    << "# The binary and the catalog the submitting shell used, unless the job's environment\n"
    << "# names others (the file system must show both at the same paths on every node).\n"
    << "INGRESS=\"${INGRESS:-" << job.ingress << "}\"\n"
    << "export INGRESS_CATALOG=\"${INGRESS_CATALOG:-" << job.catalog << "}\"\n"
    << "# OSMesa renders on the CPU (llvmpipe): no GPU and no display. Its threads and OpenMP's\n"
    << "# stay within the task's CPUs.\n"
    << "export LP_NUM_THREADS=\"${SLURM_CPUS_PER_TASK:-1}\" "
       "OMP_NUM_THREADS=\"${SLURM_CPUS_PER_TASK:-1}\"\n";
}

}  // namespace

std::string SlurmFolder(const SlurmJob& job) { return (fs::path(job.out) / "slurm").string(); }
std::string ArrayScriptFile(const SlurmJob& job, const SlurmArray& array) {
  return In(job, array.stem + ".sh");
}
std::string MergeScriptFile(const SlurmJob& job) { return In(job, "merge.sh"); }
std::string TaskLogPattern(const SlurmJob& job, const SlurmArray& array) {
  return In(job, "logs/" + array.stem + "-%a.log");
}
std::string TaskLog(const SlurmJob& job, const SlurmArray& array, int task) {
  return In(job, "logs/" + array.stem + "-" + std::to_string(task) + ".log");
}
std::string TaskStatusFile(const SlurmJob& job, const SlurmArray& array, int task) {
  return In(job, "status/" + array.stem + "-" + std::to_string(task));
}
std::string MergeLog(const SlurmJob& job) { return In(job, "logs/merge.log"); }
std::string FailureRecord(const SlurmJob& job) { return In(job, "failed.txt"); }

std::string ShellQuote(const std::string& word) {
  std::string out = "'";
  for (const char c : word) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string ArraySpec(const std::vector<int>& pending) {
  std::ostringstream spec;
  for (std::size_t i = 0; i < pending.size();) {
    std::size_t j = i;
    while (j + 1 < pending.size() && pending[j + 1] == pending[j] + 1) ++j;
    if (i > 0) spec << ",";
    spec << pending[i];
    if (j > i) spec << "-" << pending[j];
    i = j + 1;
  }
  return spec.str();
}

std::string ArrayScript(const SlurmJob& job, const SlurmArray& array) {
  assert(!array.pending.empty());
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by ingress: array task K of " << array.tasks << " runs " << array.what << " of "
    << job.name << ".\n"
    << "#SBATCH --job-name=ingress-" << job.name << "-" << array.stem << "\n"
    << "#SBATCH --array=" << ArraySpec(array.pending) << "\n"
    << "#SBATCH --cpus-per-task=" << array.cpus_per_task << "\n"
    << "#SBATCH --mem=" << array.memory_mb << "M\n"
    << "#SBATCH --time=" << TimeLimit(array.time_minutes) << "\n"
    << "#SBATCH --output=" << TaskLogPattern(job, array) << "\n";
  Header(job, s);
  Environment(job, s);
  const std::string status = ShellQuote(In(job, "status/" + array.stem + "-")) + "\"$K\"";
  s << "K=\"$SLURM_ARRAY_TASK_ID\"\n"
    << "rm -f " << status << "\n"
    << "\"$INGRESS\"";
  for (const std::string& word : array.task_arguments) s << " " << TaskWord(word);
  s << "\n"
    << "code=$?\n"
    << "# The exit status, for the merge job: a task Slurm killed (time, memory) leaves none.\n"
    << "echo \"$code\" > " << status << ".tmp && mv " << status << ".tmp " << status << "\n"
    << "exit \"$code\"\n";
  return s.str();
}

std::string MergeScript(const SlurmJob& job) {
  int tasks = 0;
  std::string arrays;
  for (const SlurmArray& array : job.arrays) {
    tasks += array.tasks;
    arrays += (arrays.empty() ? "" : ", ") + array.stem + ": " + std::to_string(array.tasks);
  }
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by ingress: after the array jobs, checks that each of their tasks (" << arrays
    << ")\n# succeeded, then merges the shards of " << job.name << ".\n"
    << "#SBATCH --job-name=ingress-" << job.name << "-merge\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --mem=2048M\n"
    << "#SBATCH --time=" << TimeLimit(job.merge_time_minutes) << "\n"
    << "#SBATCH --output=" << MergeLog(job) << "\n";
  Header(job, s);
  Environment(job, s);
  const std::string slurm = ShellQuote(SlurmFolder(job));
  s << "failed=()\n";
  for (const SlurmArray& array : job.arrays) {
    s << "for K in $(seq 1 " << array.tasks << "); do\n"
      << "  status=" << slurm << "/status/" << array.stem << "-$K log=" << slurm << "/logs/"
      << array.stem << "-$K.log\n"
      << "  if [ ! -f \"$status\" ]; then\n"
      << "    failed+=(\"" << array.stem
      << " task $K: no exit status (killed by Slurm: time limit, memory, node failure or "
         "scancel?); log $log\")\n"
      << "  elif [ \"$(cat \"$status\")\" != 0 ]; then\n"
      << "    failed+=(\"" << array.stem
      << " task $K: exit status $(cat \"$status\"); log $log\")\n"
      << "  fi\n"
      << "done\n";
  }
  s << "if [ ${#failed[@]} -gt 0 ]; then\n"
    << "  printf '%s\\n' \"${failed[@]}\" > " << ShellQuote(FailureRecord(job)) << "\n"
    << "  printf 'ingress: %s\\n' \"${failed[@]}\" >&2\n"
    << "  echo \"ingress: ${#failed[@]} of " << tasks << " tasks failed (listed in "
    << FailureRecord(job) << "); submit the same command again to run only what is missing\" >&2\n"
    << "  exit 1\n"
    << "fi\n"
    << "rm -f " << ShellQuote(FailureRecord(job)) << "\n";
  for (const std::vector<std::string>& command : job.merge_commands) {
    s << "\"$INGRESS\"";
    for (const std::string& word : command) s << " " << ShellQuote(word);
    s << " || exit $?\n";
  }
  return s.str();
}

}  // namespace ingress::tools
