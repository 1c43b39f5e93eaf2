#include "transport/command_sender.h"

#include <cerrno>

namespace biped {

bool CommandSender::start(const std::string& url, const std::string& channel, std::string& error) {
  if (!publisher_.open(url, error)) return false;
  channel_ = channel;
  running_.store(true, std::memory_order_relaxed);
  thread_ = std::thread([this] {
    // sem_wait is the only blocking point; the stop flag is read after each wake-up. The slot's
    // seqlock (acquire on its sequence) is what orders the command's words, not the semaphore.
    while (running_.load(std::memory_order_relaxed)) {
      if (sem_wait(&wake_) != 0 && errno == EINTR) continue;
      sendNewest();
    }
    sendNewest();  // a command posted just before stop()
  });
  return true;
}

void CommandSender::stop() {
  if (!running_.exchange(false)) return;
  sem_post(&wake_);
  if (thread_.joinable()) thread_.join();
}

void CommandSender::sendNewest() {
  const std::uint64_t v = slot_.readIfNewer(version_, copy_);
  if (v == 0) return;  // nothing new (or torn 8 times: the next command's version jump counts it)
  // The slot's version advances by 2 per write: a larger jump means commands never sent.
  superseded_.fetch_add(static_cast<std::int64_t>((v - version_) / 2) - 1, std::memory_order_relaxed);
  version_ = v;
  const std::int64_t t0 = monotonicNs();
  const bool ok = publisher_.publish(channel_.c_str(), copy_.message);
  const std::int64_t t1 = monotonicNs();
  (ok ? sent_ : failures_).fetch_add(1, std::memory_order_relaxed);
  timing_.add(copy_.deadline_ns, copy_.wake_ns, t0, t1);
}

}  // namespace biped
