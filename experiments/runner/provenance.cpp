#include "experiments/runner/provenance.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "build_info.h"

namespace perceptbench::experiments {
namespace {

// Output of a shell command (trailing newline removed); empty when it fails.
std::string CommandOutput(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  if (::pclose(pipe) != 0) return "";
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string FirstLineWith(const std::string& path, const std::string& prefix) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) == 0) {
      const auto pos = line.find_first_of(":=", prefix.size());
      std::string v = pos == std::string::npos ? line : line.substr(pos + 1);
      while (!v.empty() && (v.front() == ' ' || v.front() == '\t' || v.front() == '"')) v.erase(v.begin());
      while (!v.empty() && v.back() == '"') v.pop_back();
      return v;
    }
  }
  return "unknown";
}

}  // namespace

GitState ReadGitState() {
  GitState g;
  const std::string dir = std::string("'") + PB_SOURCE_DIR + "'";
  g.commit = CommandOutput("git -C " + dir + " rev-parse HEAD 2>/dev/null");
  if (g.commit.empty()) {
    g.commit = "unknown";
    return g;
  }
  g.dirty = !CommandOutput("git -C " + dir + " status --porcelain --untracked-files=no 2>/dev/null").empty();
  return g;
}

nlohmann::json CollectProvenance(const GitState& git) {
  char host[256] = {0};
  ::gethostname(host, sizeof(host) - 1);
  const char* lp = std::getenv("LP_NUM_THREADS");
  nlohmann::json j;
  j["git"] = {{"commit", git.commit}, {"dirty", git.dirty}};
  j["build"] = {{"type", PB_BUILD_TYPE},
                {"compiler", PB_COMPILER},
                {"version", PB_VERSION},
                {"warning", std::string(PB_BUILD_TYPE) == "Release" ? "" : "not a Release build: timings are not comparable"}};
  j["libraries"] = {{"pcl", PB_PCL_VERSION}, {"opencv", PB_OPENCV_VERSION}, {"assimp", PB_ASSIMP_VERSION}};
  j["host"] = {{"name", host},
               {"cpu", FirstLineWith("/proc/cpuinfo", "model name")},
               {"hardware_threads", std::thread::hardware_concurrency()},
               {"os", FirstLineWith("/etc/os-release", "PRETTY_NAME")},
               {"lp_num_threads", lp ? lp : ""}};
  return j;
}

std::string UtcNowIso8601() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace perceptbench::experiments
