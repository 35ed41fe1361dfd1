#include "chladni/staging_cleanup.hpp"

#include <fmt/format.h>
#include <semaphore.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <thread>
#include <vector>

namespace chladni {
namespace fs = std::filesystem;

namespace {

// The handler may only use async-signal-safe calls: it records the signal and posts a
// semaphore. The removal itself runs on an ordinary thread, which may allocate and lock.
sem_t g_interrupt;
volatile std::sig_atomic_t g_signal = 0;

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::vector<fs::path>& in_progress() {
  static std::vector<fs::path> paths;
  return paths;
}

void on_interrupt(int sig) {
  if (g_signal != 0) _exit(128 + sig);  // a second interrupt: leave at once
  g_signal = sig;
  sem_post(&g_interrupt);
}

fs::path marker_folder() {
  if (const char* cache = std::getenv("XDG_CACHE_HOME"); cache && *cache)
    return fs::path(cache) / "chladni" / "staging";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "chladni" / "staging";
  return {};
}

fs::path marker_of(const fs::path& staging) {
  const fs::path folder = marker_folder();
  if (folder.empty()) return {};
  return folder / fmt::format("{}-{}", ::getpid(), std::hash<std::string>{}(staging.string()));
}

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  for (int attempt = 0; attempt < 3; ++attempt) {  // a writer may add a file meanwhile
    fs::remove_all(p, ec);
    if (!ec) return;
  }
}

void remove_in_progress(int sig) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  for (const fs::path& p : in_progress()) {
    remove_quietly(p);
    remove_quietly(p.string() + ".old");
    remove_quietly(marker_of(p));
  }
  if (!in_progress().empty())
    fmt::print(stderr, "\nchladni: interrupted; removed the unfinished result ({})\n",
               in_progress().front().string());
  std::signal(sig, SIG_DFL);
  ::raise(sig);  // end as the signal would have, so the shell sees it
  _exit(128 + sig);
}

bool process_gone(long pid) {
  return pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

long staging_pid(const std::string& filename) {
  const std::size_t at = filename.rfind(".tmp-");
  if (filename.empty() || filename[0] != '.' || at == std::string::npos || at == 0) return 0;
  char* end = nullptr;
  const long pid = std::strtol(filename.c_str() + at + 5, &end, 10);
  const std::string rest = end ? end : "";
  return rest.empty() || rest == ".old" ? pid : 0;
}

void install_interrupt_cleanup() {
  if (sem_init(&g_interrupt, 0, 0) != 0) return;
  std::thread([] {
    while (sem_wait(&g_interrupt) != 0 && errno == EINTR) {
    }
    remove_in_progress(g_signal);
  }).detach();
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &action, nullptr);
}

void register_staging(const fs::path& staging) {
  const fs::path absolute = fs::absolute(staging);
  std::lock_guard<std::mutex> lock(registry_mutex());
  in_progress().push_back(absolute);
  const fs::path marker = marker_of(absolute);
  if (marker.empty()) return;
  std::error_code ec;
  fs::create_directories(marker.parent_path(), ec);
  std::ofstream(marker) << absolute.string() << '\n';
}

void forget_staging(const fs::path& staging) {
  commit_staging(staging, [] {});
}

void commit_staging(const fs::path& staging, const std::function<void()>& rename) {
  const fs::path absolute = fs::absolute(staging);
  std::lock_guard<std::mutex> lock(registry_mutex());
  rename();
  auto& paths = in_progress();
  std::erase(paths, absolute);
  std::error_code ec;
  if (const fs::path marker = marker_of(absolute); !marker.empty()) fs::remove(marker, ec);
}

void remove_abandoned_staging_everywhere() {
  const fs::path folder = marker_folder();
  std::error_code ec;
  if (folder.empty() || !fs::is_directory(folder, ec)) return;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (!process_gone(std::strtol(name.c_str(), nullptr, 10))) continue;
    std::string target;
    std::getline(std::ifstream(entry.path()), target);
    const fs::path staging(target);
    // Only what has a staging directory's name is removed, whatever the marker says.
    if (staging_pid(staging.filename().string()) == std::strtol(name.c_str(), nullptr, 10)) {
      remove_quietly(staging);
      remove_quietly(staging.string() + ".old");
    }
    fs::remove(entry.path(), ec);
  }
}

}  // namespace chladni
