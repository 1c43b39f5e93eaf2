// The bus's own cost, without the firmware: a motor command published at the loop's rate from the
// loop's CPU (SCHED_FIFO 80, LcmPublisher: the firmware's own send path) to one receiver waiting in
// lcm_handle on the other CPU (SCHED_FIFO 70, like the SIL plant), each on its own LCM instance,
// with the bus as the firmware has it: a second receiving instance on the sender's CPU (the
// firmware's own reception, subscribed to other channels; udpm delivers every datagram to every
// socket of the group, so each send also copies into it; --no-own-receiver leaves it out).
// Records per message the publish's duration (encode + lcm_publish: the span the firmware's command
// latency ends with) and the delivery (publish start to the receiver's handler). tools/timing-report
// measures it beside each firmware run: "the firmware adds nothing of its own" is judged against it.
// Usage: lcm-bare-latency [--url URL] [--rate-hz 1000] [--seconds 10] [--sender-cpu 1] [--receiver-cpu 0]
//                          [--json FILE]
// Exit codes: 0 measured, 1 LCM or a write failed, 2 usage.
#include <dirent.h>
#include <lcm/lcm.h>
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "biped_lcm/motor_command_t.hpp"
#include "common/cli_args.h"
#include "platform/loop_timing.h"
#include "transport/lcm_io.h"

namespace biped {
namespace {

constexpr const char* kChannel = "BARE_LATENCY_COMMAND";

std::int64_t nowNs() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

// Pins the calling thread and asks for SCHED_FIFO; says what it got.
std::string placeThread(int cpu, int priority) {
  std::string got;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  got += pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0 ? "pinned" : "not pinned";
  sched_param p{};
  p.sched_priority = priority;
  got += pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0 ? ", SCHED_FIFO" : ", ordinary scheduling";
  return got;
}

std::set<int> threadIds() {
  std::set<int> ids;
  if (DIR* d = opendir("/proc/self/task")) {
    while (const dirent* e = readdir(d))
      if (const int id = std::atoi(e->d_name); id > 0) ids.insert(id);
    closedir(d);
  }
  return ids;
}

// The threads LCM created since `before` (its udpm reading threads): onto cpu at priority.
void placeNewThreads(const std::set<int>& before, int cpu, int priority) {
  for (const int id : threadIds()) {
    if (before.count(id)) continue;
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    sched_setaffinity(id, sizeof(set), &set);
    sched_param p{};
    p.sched_priority = priority;
    sched_setscheduler(id, SCHED_FIFO, &p);
  }
}

void ignoreMessage(const lcm_recv_buf_t*, const char*, void*) {}

struct Receiver {
  std::vector<std::int64_t>* sent_at = nullptr;  // publish start per seq, written before the publish
  Histogram delivery;
  LoopTiming::Stat delivery_stat;
  std::atomic<std::int64_t> received{0};
};

void onMessage(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  const std::int64_t t = nowNs();
  auto* r = static_cast<Receiver*>(user);
  biped_lcm::motor_command_t m;
  if (m.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) < 0) return;
  if (m.seq < 0 || m.seq >= static_cast<std::int64_t>(r->sent_at->size())) return;
  const double us = static_cast<double>(t - (*r->sent_at)[static_cast<std::size_t>(m.seq)]) * 1e-3;
  r->delivery.add(us);
  r->delivery_stat.add(us);
  r->received.fetch_add(1, std::memory_order_release);
}

void writeStat(std::ostream& o, const char* name, const LoopTiming::Stat& s, const Histogram& h) {
  o << "  \"" << name << "\": {\"n\": " << s.n << ", \"avg\": " << s.avg() << ", \"max\": " << s.max
    << ", \"p50\": " << h.percentile(50) << ", \"p99\": " << h.percentile(99) << "}";
}

int run(int argc, char** argv) {
  cli::Args args({{"url", true, "LCM URL (default: LCM's, udpm://239.255.76.67:7667?ttl=0)", "URL"},
                  {"rate-hz", true, "messages a second (default 1000)", "HZ"},
                  {"seconds", true, "how long (default 10)", "S"},
                  {"sender-cpu", true, "the sender's CPU (default 1)", "N"},
                  {"receiver-cpu", true, "the receiver's CPU (default 0)", "N"},
                  {"json", true, "write the figures here", "FILE"},
                  {"no-own-receiver", false, "no second receiving instance on the sender's CPU", ""},
                  {"help", false, "this text", ""}});
  if (!args.parse(argc, argv)) {
    std::cerr << "lcm-bare-latency: " << args.error() << "\n";
    return 2;
  }
  if (args.has("help")) {
    std::cout << args.usage("lcm-bare-latency",
                            "A bare motor command over LCM at the loop's rate: publish time and delivery.\n"
                            "Exit codes: 0 measured, 1 LCM or a write failed, 2 usage.");
    return 0;
  }
  double rate = 1000, seconds = 10, sender_cpu = 1, receiver_cpu = 0;
  if (!args.number("rate-hz", 1000, rate) || !args.number("seconds", 10, seconds) ||
      !args.number("sender-cpu", 1, sender_cpu) || !args.number("receiver-cpu", 0, receiver_cpu)) {
    std::cerr << "lcm-bare-latency: " << args.error() << "\n";
    return 2;
  }
  if (rate < 1 || rate > 20000 || seconds <= 0 || seconds > 3600 || sender_cpu < 0 || receiver_cpu < 0) {
    std::cerr << "lcm-bare-latency: --rate-hz in [1, 20000], --seconds in (0, 3600], CPUs >= 0\n";
    return 2;
  }
  const std::string url = args.string("url", "udpm://239.255.76.67:7667?ttl=0");
  const auto count = static_cast<std::int64_t>(rate * seconds);
  std::vector<std::int64_t> sent_at(static_cast<std::size_t>(count), 0);

  // The sender's own reception first (its LCM thread on the sender's CPU, one below the sender, as
  // the firmware's), then the receiver's.
  lcm_t* own = nullptr;
  std::atomic<bool> receiving{true};
  std::thread own_thread;
  if (!args.has("no-own-receiver")) {
    const std::set<int> before = threadIds();
    own = lcm_create(url.c_str());
    if (own == nullptr) {
      std::cerr << "lcm-bare-latency: cannot open " << url << "\n";
      return 1;
    }
    lcm_subscribe(own, "BARE_LATENCY_OTHER", ignoreMessage, nullptr);
    lcm_get_fileno(own);  // udpm makes its socket and reading thread here, not at create
    own_thread = std::thread([&] {
      placeThread(static_cast<int>(sender_cpu), 79);
      while (receiving.load(std::memory_order_relaxed)) lcm_handle_timeout(own, 50);
    });
    placeNewThreads(before, static_cast<int>(sender_cpu), 79);
  }
  const std::set<int> before_rx = threadIds();
  lcm_t* rx = lcm_create(url.c_str());
  if (rx == nullptr) {
    std::cerr << "lcm-bare-latency: cannot open " << url << "\n";
    receiving = false;
    if (own_thread.joinable()) own_thread.join();
    if (own) lcm_destroy(own);
    return 1;
  }
  Receiver receiver;
  receiver.sent_at = &sent_at;
  lcm_subscribe(rx, kChannel, onMessage, &receiver);
  lcm_get_fileno(rx);
  // LCM's udpm provider reads its socket on a thread of its own, created by the subscribe: it
  // goes with the receiver (otherwise ordinary scheduling delays deliveries by up to ms).
  placeNewThreads(before_rx, static_cast<int>(receiver_cpu), 70);
  const std::string library_threads = own ? "a second receiving instance on the sender's CPU" : "one receiver";
  std::string receiver_placement;
  std::thread rx_thread([&] {
    receiver_placement = placeThread(static_cast<int>(receiver_cpu), 70);
    while (receiving.load(std::memory_order_relaxed)) lcm_handle_timeout(rx, 50);
  });

  LcmPublisher publisher;
  std::string error;
  if (!publisher.open(url, error)) {
    std::cerr << "lcm-bare-latency: " << error << "\n";
    receiving = false;
    rx_thread.join();
    if (own_thread.joinable()) own_thread.join();
    lcm_destroy(rx);
    if (own) lcm_destroy(own);
    return 1;
  }
  Histogram publish_hist;
  LoopTiming::Stat publish_stat;
  std::int64_t failures = 0;
  std::string sender_placement;
  std::thread tx_thread([&] {
    sender_placement = placeThread(static_cast<int>(sender_cpu), 80);
    biped_lcm::motor_command_t m{};
    const auto period = static_cast<std::int64_t>(1e9 / rate);
    std::int64_t deadline = nowNs() + 100 * period;  // the receiver is up by then
    for (std::int64_t k = 0; k < count; ++k, deadline += period) {
      const timespec ts{static_cast<time_t>(deadline / 1000000000LL), static_cast<long>(deadline % 1000000000LL)};
      while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
      }
      m.seq = k;
      m.utime = deadline / 1000;
      const std::int64_t t0 = nowNs();
      sent_at[static_cast<std::size_t>(k)] = t0;
      std::atomic_thread_fence(std::memory_order_release);
      if (!publisher.publish(kChannel, m)) ++failures;
      const double us = static_cast<double>(nowNs() - t0) * 1e-3;
      publish_hist.add(us);
      publish_stat.add(us);
    }
  });
  tx_thread.join();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last deliveries
  receiving = false;
  rx_thread.join();
  if (own_thread.joinable()) own_thread.join();
  lcm_destroy(rx);
  if (own) lcm_destroy(own);

  const std::int64_t received = receiver.received.load(std::memory_order_acquire);
  std::printf(
      "lcm-bare-latency: %lld sent (%lld failed), %lld received; publish p50/p99/max %.0f/%.0f/%.1f us, "
      "delivery p50/p99/max %.0f/%.0f/%.1f us (sender %s on CPU %d, receiver %s on CPU %d, %s)\n",
      static_cast<long long>(count), static_cast<long long>(failures), static_cast<long long>(received),
      publish_hist.percentile(50), publish_hist.percentile(99), publish_stat.max, receiver.delivery.percentile(50),
      receiver.delivery.percentile(99), receiver.delivery_stat.max, sender_placement.c_str(),
      static_cast<int>(sender_cpu), receiver_placement.c_str(), static_cast<int>(receiver_cpu),
      library_threads.c_str());
  if (args.has("json")) {
    std::ofstream o(args.string("json"));
    o << "{\n  \"rate_hz\": " << rate << ", \"seconds\": " << seconds << ", \"sent\": " << count
      << ", \"failures\": " << failures << ", \"received\": " << received << ",\n";
    writeStat(o, "publish_us", publish_stat, publish_hist);
    o << ",\n";
    writeStat(o, "delivery_us", receiver.delivery_stat, receiver.delivery);
    o << "\n}\n";
    o.close();
    if (!o) {
      std::cerr << "lcm-bare-latency: cannot write " << args.string("json") << "\n";
      return 1;
    }
  }
  return failures == 0 && received > 0 ? 0 : 1;
}

}  // namespace
}  // namespace biped

int main(int argc, char** argv) { return biped::run(argc, argv); }
