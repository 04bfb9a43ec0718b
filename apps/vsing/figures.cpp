// The figure server pool: worker threads each own one `python3 analysis/figure_server.py` process started
// with posix_spawn (an argument vector, no shell) and hand it queued jobs one at a time over a pipe.
#include "figures.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <iostream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "vsing/core/types.h"
#include "vsing/runtime/install_dir.h"

extern char** environ;

namespace vsing::app {
namespace {

struct Job {
  long id = 0;
  std::string script;
  std::vector<std::string> args;
  std::function<void()> on_done;
  bool finished = false, skipped = false;
  int rc = 0;
  double seconds = 0, cpu_seconds = 0;
  std::string error;
};

std::string describe(const Job& j) {
  std::string s = j.script;
  for (const auto& a : j.args) s += " " + a;
  return s;
}

// A descriptor at 10 or above with close-on-exec set, so that dup2 onto 0 and 3 in the child never has the
// same number as its source (dup2(fd, fd) would keep close-on-exec) and no other child inherits it.
int high_fd(int fd) {
  const int h = ::fcntl(fd, F_DUPFD_CLOEXEC, 10);
  ::close(fd);
  if (h < 0) throw Error(std::string("figures: fcntl failed: ") + std::strerror(errno));
  return h;
}

// One python process speaking analysis/figure_server.py's line protocol.
class ServerProcess {
 public:
  ~ServerProcess() { stop(); }

  // Spawns `python` and reads its greeting. False (with the reason) when it cannot draw.
  bool start(const std::string& python, std::string& why) {
    int in[2], out[2];
    if (::pipe(in) != 0 || ::pipe(out) != 0) {
      why = std::string("pipe: ") + std::strerror(errno);
      return false;
    }
    const int child_in = high_fd(in[0]), to_child = high_fd(in[1]);
    const int from_child = high_fd(out[0]), child_reply = high_fd(out[1]);
    const std::string script = (analysis_dir() / "figure_server.py").string();
    const std::string dir = analysis_dir().string();
    std::vector<std::string> argv_s = {python, script, "--dir", dir, "--reply-fd", "3"};
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, child_in, 0);
    posix_spawn_file_actions_adddup2(&fa, 2, 1);  // script chatter goes to vsing's stderr, not its stdout
    posix_spawn_file_actions_adddup2(&fa, child_reply, 3);
    posix_spawnattr_t at;
    posix_spawnattr_init(&at);
    sigset_t none, def;
    sigemptyset(&none);
    sigemptyset(&def);
    sigaddset(&def, SIGPIPE);
    posix_spawnattr_setsigmask(&at, &none);  // the worker thread blocks SIGPIPE; the child must not
    posix_spawnattr_setsigdefault(&at, &def);
    posix_spawnattr_setflags(&at, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    const bool path_search = python.find('/') == std::string::npos;
    const int err = path_search ? posix_spawnp(&pid_, python.c_str(), &fa, &at, argv.data(), environ)
                                : posix_spawn(&pid_, python.c_str(), &fa, &at, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    posix_spawnattr_destroy(&at);
    ::close(child_in);
    ::close(child_reply);
    if (err != 0) {
      pid_ = -1;
      ::close(to_child);
      ::close(from_child);
      why = python + ": " + std::strerror(err);
      return false;
    }
    to_ = to_child;
    from_ = ::fdopen(from_child, "r");
    nlohmann::json hello;
    if (!read_reply(hello)) {
      why = python + ": exited before it was ready";
      stop();
      return false;
    }
    if (!hello.value("ready", false)) {
      why = python + ": " + hello.value("error", std::string("not ready"));
      stop();
      return false;
    }
    return true;
  }

  // Runs one job; false when the process died (the job's error then says how).
  bool run(Job& j) {
    const nlohmann::json line = {{"id", j.id}, {"script", j.script}, {"args", j.args}};
    const std::string text = line.dump() + "\n";
    if (!write_all(text)) {
      j.rc = -1, j.error = "the figure server is gone (" + std::string(std::strerror(errno)) + ")";
      return false;
    }
    nlohmann::json r;
    if (!read_reply(r)) {
      j.rc = -1;
      j.error = "the figure server died" + exit_text();
      return false;
    }
    j.rc = r.value("rc", 1);
    j.seconds = r.value("seconds", 0.0);
    j.cpu_seconds = r.value("cpu_seconds", 0.0);
    j.error = r.value("error", std::string());
    return true;
  }

  void stop() {
    if (to_ >= 0) ::close(to_), to_ = -1;
    if (from_) std::fclose(from_), from_ = nullptr;
    if (pid_ > 0) {
      int st = 0;
      while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
    }
  }

 private:
  bool write_all(const std::string& s) {
    std::size_t done = 0;
    while (done < s.size()) {
      const ssize_t n = ::write(to_, s.data() + done, s.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }
  bool read_reply(nlohmann::json& j) {
    if (!from_) return false;
    char* buf = nullptr;
    std::size_t cap = 0;
    const ssize_t n = ::getline(&buf, &cap, from_);
    const std::string s = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
    std::free(buf);
    if (n <= 0) return false;
    j = nlohmann::json::parse(s, nullptr, false);
    return !j.is_discarded();
  }
  std::string exit_text() {
    if (pid_ <= 0) return "";
    int st = 0;
    if (::waitpid(pid_, &st, 0) != pid_) return "";
    pid_ = -1;
    if (WIFSIGNALED(st)) return " (signal " + std::to_string(WTERMSIG(st)) + ")";
    return " (exit " + std::to_string(WEXITSTATUS(st)) + ")";
  }

  pid_t pid_ = -1;
  int to_ = -1;
  FILE* from_ = nullptr;
};

std::vector<std::string> python_candidates() {
  if (const char* p = std::getenv("VSING_PYTHON"); p && *p) return {p};  // exactly this one
  std::vector<std::string> c;
  for (std::string s : {std::string(VSING_PYTHON), std::string("/usr/bin/python3"), std::string("python3")})
    if (!s.empty() && std::find(c.begin(), c.end(), s) == c.end()) c.push_back(s);
  return c;
}

int default_workers() {
  if (const char* w = std::getenv("VSING_FIGURE_WORKERS")) {
    const int n = std::atoi(w);
    if (n >= 1 && n <= 16) return n;
    throw Error(std::string("VSING_FIGURE_WORKERS: expected an integer in [1, 16], found '") + w + "'");
  }
  return std::thread::hardware_concurrency() >= 2 ? 2 : 1;
}

class Pool {
 public:
  static Pool& get() {
    static Pool p;
    return p;
  }
  ~Pool() {
    {
      std::lock_guard lk(m_);
      stopping_ = true;
      for (auto& j : queue_) j->finished = j->skipped = true;
      queue_.clear();
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
  }

  std::shared_ptr<Job> submit(const std::string& script, const std::vector<std::string>& args, std::function<void()> cb) {
    auto j = std::make_shared<Job>();
    j->script = script, j->args = args, j->on_done = std::move(cb);
    std::lock_guard lk(m_);
    j->id = ++next_id_;
    if (available_ == 0) {
      j->finished = j->skipped = true;
      return j;
    }
    queue_.push_back(j);
    // One more worker when every existing one is busy or starting: a lone synchronous job needs one.
    if (static_cast<int>(threads_.size()) < max_workers_ && static_cast<int>(queue_.size()) > idle_)
      threads_.emplace_back([this, k = threads_.size()] { work(k); });
    cv_.notify_one();
    return j;
  }

  void wait(const std::vector<std::shared_ptr<Job>>& jobs) {
    std::unique_lock lk(m_);
    done_cv_.wait(lk, [&] { return std::all_of(jobs.begin(), jobs.end(), [](const auto& j) { return j->finished; }); });
  }

  // Drops the jobs not started yet (a failed run does not wait for its pictures).
  void cancel(const std::vector<std::shared_ptr<Job>>& jobs) {
    std::lock_guard lk(m_);
    for (const auto& j : jobs) {
      auto it = std::find(queue_.begin(), queue_.end(), j);
      if (it != queue_.end()) queue_.erase(it), j->finished = j->skipped = true;
    }
    done_cv_.notify_all();
  }

  bool available() {
    {
      std::lock_guard lk(m_);
      if (available_ >= 0) return available_ == 1;
    }
    // Nothing drew yet: a probe job that runs no script settles the question.
    auto j = submit("", {}, {});
    wait({j});
    std::lock_guard lk(m_);
    return available_ == 1;
  }

 private:
  Pool() : max_workers_(default_workers()) {}

  void work(std::size_t k) {
    sigset_t pipe;  // a dead server must be an error on write(), not the end of vsing
    sigemptyset(&pipe);
    sigaddset(&pipe, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe, nullptr);
    ServerProcess proc;
    bool running = false;
    for (;;) {
      std::shared_ptr<Job> j;
      {
        std::unique_lock lk(m_);
        ++idle_;
        cv_.wait(lk, [&] { return stopping_ || !queue_.empty(); });
        --idle_;
        if (queue_.empty()) return;
        j = queue_.front();
        queue_.pop_front();
      }
      if (!running) running = start(proc, k);
      if (!running) {
        finish(j, true);
        continue;
      }
      if (!j->script.empty() && !proc.run(*j)) running = false, proc.stop();  // the next job gets a fresh one
      finish(j, false);
    }
  }

  // Worker 0 finds the interpreter; the others use the one it found.
  bool start(ServerProcess& proc, std::size_t k) {
    std::unique_lock lk(m_);
    if (k != 0 || available_ >= 0) {
      probe_cv_.wait(lk, [&] { return available_ >= 0; });
      if (available_ == 0) return false;
      const std::string py = python_;
      lk.unlock();
      std::string why;
      if (proc.start(py, why)) return true;
      std::cerr << "vsing: figure server: " << why << "\n";
      return false;
    }
    lk.unlock();
    std::string why, found;
    for (const auto& cand : python_candidates()) {
      std::string w;
      if (proc.start(cand, w)) {
        found = cand;
        break;
      }
      why += (why.empty() ? "" : "; ") + w;
    }
    lk.lock();
    available_ = found.empty() ? 0 : 1;
    python_ = found;
    if (found.empty()) {
      std::cerr << "vsing: no python3 with matplotlib and numpy found (" << why << "): pictures are skipped\n";
      for (auto& q : queue_) q->finished = q->skipped = true;
      queue_.clear();
      done_cv_.notify_all();
    }
    probe_cv_.notify_all();
    return !found.empty();
  }

  void finish(const std::shared_ptr<Job>& j, bool skipped) {
    std::lock_guard lk(m_);
    j->finished = true;
    j->skipped = skipped;
    done_cv_.notify_all();
  }

  std::mutex m_;
  std::condition_variable cv_, done_cv_, probe_cv_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::vector<std::thread> threads_;
  int max_workers_ = 1, idle_ = 0;
  int available_ = -1;  // -1 not known yet, 0 no interpreter draws, 1 python_ does
  std::string python_;
  long next_id_ = 0;
  bool stopping_ = false;
};

bool g_enabled = true;
std::vector<std::shared_ptr<Job>>* g_batch = nullptr;  // the jobs of the current FigureBatch

std::string failure_text(const Job& j) {
  return "analysis script " + j.script + " failed (" + (j.error.empty() ? "exit " + std::to_string(j.rc) : j.error) +
         "; arguments: " + describe(j).substr(j.script.size() + (j.args.empty() ? 0 : 1)) + ")";
}

}  // namespace

std::filesystem::path analysis_dir() {
  if (const char* d = std::getenv("VSING_ANALYSIS_DIR")) return d;
#ifdef VSING_INSTALL_ANALYSIS_REL
  if (auto d = installed_dir(VSING_INSTALL_ANALYSIS_REL); !d.empty()) return d;  // <prefix>/share/vsing/analysis
#endif
  return VSING_ANALYSIS_DIR;
}

void set_figures_enabled(bool on) { g_enabled = on; }
bool figures_enabled() { return g_enabled; }
bool figures_available() { return g_enabled && Pool::get().available(); }

bool run_analysis_script(const std::string& script, const std::vector<std::string>& args, std::function<void()> on_done) {
  if (!g_enabled) return false;
  if (script.empty()) throw Error("run_analysis_script: empty script name");
  auto j = Pool::get().submit(script, args, std::move(on_done));
  if (g_batch) {
    g_batch->push_back(j);
    return true;
  }
  Pool::get().wait({j});
  if (j->skipped) return false;
  if (j->rc != 0) throw Error(failure_text(*j));
  if (j->on_done) j->on_done();
  return true;
}

FigureBatch::FigureBatch() {
  if (g_batch) throw Error("FigureBatch: already inside a batch");
  g_batch = new std::vector<std::shared_ptr<Job>>();
}

FigureBatch::~FigureBatch() {
  if (!g_batch) return;
  Pool::get().cancel(*g_batch);
  Pool::get().wait(*g_batch);
  delete g_batch;
  g_batch = nullptr;
}

int FigureBatch::wait() {
  if (!g_batch) return 0;
  std::vector<std::shared_ptr<Job>> jobs;
  jobs.swap(*g_batch);
  Pool::get().wait(jobs);
  std::string failed;
  int ran = 0, nfailed = 0;
  for (const auto& j : jobs) {
    if (j->skipped) continue;
    ++ran;
    timings_.push_back({describe(*j), j->seconds, j->cpu_seconds});
    if (j->rc != 0) {
      ++nfailed;
      failed += (failed.empty() ? "" : "; ") + failure_text(*j);
    } else if (j->on_done) {
      j->on_done();
    }
  }
  if (nfailed) throw Error(failed);
  return ran;
}

}  // namespace vsing::app
