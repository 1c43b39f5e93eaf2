// lcm-record: records an LCM bus into an event log in lcm-logger's format (see --help).
//
// Why not lcm-logger: in the lockstep SIL every tick puts three messages on the bus, and
// lcm-logger (LCM 1.3) hands each one over three threads (LCM's receive thread, a glib main
// loop, a writer thread) with a malloc each: about 12 context switches a tick, more than the
// plant and the firmware together, and each message wakes an idle CPU (docs/speed.md). Here LCM's
// receive thread queues each message (it still wakes for each) and the main thread writes what is
// queued in batches into a 1 MiB stdio buffer: one thread woken a message instead of three, no
// allocation a message. The file is LCM's own format, written by LCM's own
// lcm_eventlog_write_event, so lcm-logplayer, lcm-spy and lcm-log-csv read it as they read
// lcm-logger's.
#include <lcm/eventlog.h>
#include <lcm/lcm.h>
#include <sched.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <string>
#include <string_view>

#include "common/cli_args.h"
#include "transport/lcm_bus.h"

namespace {

constexpr int kQueueCapacity = 100000;
// Signals received: the first ends the recording (what is queued is still written), a second
// stops even that drain.
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = g_stop + 1; }

struct Recorder {
  lcm_eventlog_t* log = nullptr;
  std::int64_t messages = 0, bytes = 0, write_errors = 0;
  std::map<std::string, std::int64_t, std::less<>> per_channel;  // found by string_view: no allocation a message
};

void record(const lcm_recv_buf_t* rbuf, const char* channel, void* user) {
  auto* r = static_cast<Recorder*>(user);
  lcm_eventlog_event_t e{};
  e.timestamp = rbuf->recv_utime;
  e.channellen = static_cast<std::int32_t>(std::strlen(channel));
  e.datalen = static_cast<std::int32_t>(rbuf->data_size);
  e.channel = const_cast<char*>(channel);  // LCM's API takes non-const; it only reads them
  e.data = rbuf->data;
  if (lcm_eventlog_write_event(r->log, &e) != 0) {
    ++r->write_errors;
    return;
  }
  ++r->messages;
  r->bytes += e.datalen;
  const std::string_view name(channel);
  if (auto it = r->per_channel.find(name); it != r->per_channel.end()) {
    ++it->second;
  } else {
    r->per_channel.emplace(name, 1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"log", true, "the event log to write (overwritten)", "FILE"},
                  {"lcm-url", true, "the bus (default: LCM's default, or $LCM_DEFAULT_URL)", "URL"},
                  {"channel", true, "record only channels matching this regex (default .*)", "REGEX"},
                  {"batch-ms", true, "write what arrived every MS ms instead of waking for each message (default 5; 0: at once)", "MS"},
                  {"quiet", false, "no counts at the end", ""},
                  {"help", false, "show this help", ""}});
  if (!args.parse(argc, argv)) {
    std::fprintf(stderr, "lcm-record: %s\n", args.error().c_str());
    return cli::kExitUsage;
  }
  if (args.has("help")) {
    std::fputs(args.usage("lcm-record",
                          "Records every message on the bus (or those whose channel matches --channel) into an LCM\n"
                          "event log in lcm-logger's format, until SIGINT or SIGTERM; then drains what LCM has\n"
                          "queued (a second signal stops that), closes the file and prints the count per channel.\n"
                          "On udpm the receive times in the log are taken on arrival whatever --batch-ms; on tcpq\n"
                          "LCM takes them when a message is handled: use --batch-ms 0 there.\n"
                          "Exit codes: 0 recorded, 1 a write or a receive failed or the bus or the file could not\n"
                          "be opened, 2 usage.")
                   .c_str(),
               stdout);
    return 0;
  }
  double batch = 5;
  if (!args.number("batch-ms", 5, batch) || batch < 0 || batch > 1000 || batch != std::floor(batch) || !args.has("log")) {
    std::fprintf(stderr, "lcm-record: %s\n",
                 !args.has("log") ? "--log FILE is required (see --help)" : "--batch-ms must be an integer in [0, 1000]");
    return cli::kExitUsage;
  }
  const long batch_ms = static_cast<long>(batch);
  const std::string url = args.string("lcm-url"), regex = args.string("channel", ".*"), path = args.string("log");
  const bool quiet = args.has("quiet");

  Recorder r;
  r.log = lcm_eventlog_create(path.c_str(), "w");
  if (r.log == nullptr) {
    std::fprintf(stderr, "lcm-record: cannot write %s: %s\n", path.c_str(), std::strerror(errno));
    return 1;
  }
  // Before any write: a large buffer makes one write(2) per ~3000 SIL messages instead of ~10.
  static char buffer[1 << 20];
  std::setvbuf(r.log->f, buffer, _IOFBF, sizeof buffer);
  // Recording is throughput work: SCHED_BATCH (inherited by LCM's reading thread, made below)
  // lets a woken recorder wait for the tick instead of preempting the plant or the firmware.
  const sched_param batch_policy{};
  sched_setscheduler(0, SCHED_BATCH, &batch_policy);
  lcm_t* lcm = biped::openLcmBus(url.empty() ? nullptr : url.c_str());
  if (lcm == nullptr) {
    std::fprintf(stderr, "lcm-record: cannot open the LCM bus %s\n", url.empty() ? "(default)" : url.c_str());
    lcm_eventlog_destroy(r.log);
    return 1;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  lcm_subscription_t* sub = lcm_subscribe(lcm, regex.c_str(), record, &r);
  if (sub == nullptr) {
    std::fprintf(stderr, "lcm-record: cannot subscribe to '%s' (not a valid channel regex?)\n", regex.c_str());
    lcm_destroy(lcm);
    lcm_eventlog_destroy(r.log);
    return 1;
  }
  // LCM 1.3 drops, uncounted, what exceeds a subscription's queue (30 by default): room for far
  // more than a batch. (A stall of this whole process stalls LCM's reading thread too; then the
  // kernel's socket buffer is the limit.)
  lcm_subscription_set_queue_capacity(sub, kQueueCapacity);
  // udpm joins the group and starts its reading thread at the first handle: do it now, not after
  // the first batch's sleep.
  if (lcm_get_fileno(lcm) < 0) {
    std::fprintf(stderr, "lcm-record: cannot receive on the LCM bus %s\n", url.empty() ? "(default)" : url.c_str());
    lcm_destroy(lcm);
    lcm_eventlog_destroy(r.log);
    return 1;
  }
  // Batches: LCM's reading thread queues what arrives; this thread is not waiting on the queue's
  // pipe meanwhile, so no message wakes it (a wake-up of an idle CPU is what the recorder cost
  // the lockstep SIL, docs/speed.md), and every batch_ms it writes all that is queued.
  const timespec pause{batch_ms / 1000, (batch_ms % 1000) * 1000000L};
  const timespec back_off{0, 10000000};
  std::int64_t handle_errors = 0;
  while (g_stop == 0) {
    if (batch_ms == 0) {
      if (lcm_handle_timeout(lcm, 100) < 0 && errno != EINTR) {
        ++handle_errors;
        nanosleep(&back_off, nullptr);  // a broken socket: never spin
      }
      continue;
    }
    nanosleep(&pause, nullptr);
    while (g_stop == 0 && lcm_handle_timeout(lcm, 0) > 0) {
    }
  }
  // What arrived before the signal, and what LCM's thread was still reading: until 50 ms of
  // quiet, at most 1 s (a bus that never goes quiet), or a second signal.
  timespec t0{}, t{};
  clock_gettime(CLOCK_MONOTONIC, &t0);
  for (;;) {
    clock_gettime(CLOCK_MONOTONIC, &t);
    const double elapsed = static_cast<double>(t.tv_sec - t0.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec - t0.tv_nsec);
    if (g_stop > 1 || elapsed > 1.0 || lcm_handle_timeout(lcm, 50) <= 0) break;
  }
  lcm_unsubscribe(lcm, sub);
  lcm_destroy(lcm);
  const bool flushed = std::fflush(r.log->f) == 0;
  lcm_eventlog_destroy(r.log);
  if (!flushed) ++r.write_errors;
  if (handle_errors > 0) std::fprintf(stderr, "lcm-record: %lld failed receives from the bus\n", static_cast<long long>(handle_errors));
  if (!quiet) {
    std::printf("lcm-record: %lld messages, %lld bytes into %s\n", static_cast<long long>(r.messages),
                static_cast<long long>(r.bytes), path.c_str());
    for (const auto& [channel, n] : r.per_channel) std::printf("  %s: %lld\n", channel.c_str(), static_cast<long long>(n));
  }
  if (r.write_errors > 0) {
    std::fprintf(stderr, "lcm-record: %lld messages could not be written to %s\n", static_cast<long long>(r.write_errors),
                 path.c_str());
    return 1;
  }
  return handle_errors > 0 ? 1 : 0;
}
