// foreign-state: publishes one implausible state on STATE. The firmware must drop it, count it by
// its reason, and go on with the genuine stream.
//   foreign-state [URL [SEQ UTIME]]     seq 2^62 and utime 1e14 us by default, joints at a standing
//                                       pose (finite, in range): a seq jump (and a utime jump)
//   foreign-state URL --jump seq        a copy of the next genuine state with seq + 2^40 and
//                                       utime + 1 ms: a seq jump only
//   foreign-state URL --jump utime      a copy of the next genuine state with seq + 1 and
//                                       utime + 1e14 us: a utime jump only
//   foreign-state URL --jump next       a copy of the next genuine state with seq + 1 and
//                                       utime + 1 ms: a plausible successor, which the validator
//                                       takes (only a signature tells it from the genuine one)
//   ... --key-file FILE                 (last) sign it with that key file's newest key: a faulty
//                                       publisher that holds the key; without, it is unsigned
// Exit code 0 when published, 1 otherwise (no genuine state within 2 s with --jump).
#include <lcm/lcm.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "biped_lcm/robot_state_t.hpp"
#include "transport/message_auth.h"
#include "channels.h"
#include "transport/lcm_bus.h"

namespace {

struct Follow {
  biped_lcm::robot_state_t state{};
  bool have = false;
};

void onState(const lcm_recv_buf_t* rbuf, const char*, void* user) {
  auto* f = static_cast<Follow*>(user);
  if (f->have) return;
  f->have = f->state.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) >= 0;
}

}  // namespace

int main(int argc, char** argv) {
  biped::OperatorKeyRing keys;
  if (argc > 2 && std::strcmp(argv[argc - 2], "--key-file") == 0) {
    std::string error;
    if (!biped::initCrypto() || biped::readOperatorKeys(argv[argc - 1], keys, error) != biped::KeyFileStatus::kOk) {
      std::fprintf(stderr, "foreign-state: %s\n", error.c_str());
      return 1;
    }
    argc -= 2;
  }
  const char* url = argc > 1 ? argv[1] : biped::channels::kDefaultUrl;
  const bool follow = argc > 3 && std::strcmp(argv[2], "--jump") == 0;
  if (follow && std::strcmp(argv[3], "seq") != 0 && std::strcmp(argv[3], "utime") != 0 &&
      std::strcmp(argv[3], "next") != 0) {
    std::fprintf(stderr, "foreign-state: --jump takes seq, utime or next\n");
    return 2;
  }
  lcm_t* lcm = biped::openLcmBus(url);
  if (lcm == nullptr) return 1;
  biped_lcm::robot_state_t s{};
  if (follow) {
    Follow f;
    lcm_subscription_t* sub = lcm_subscribe(lcm, biped::channels::kState, onState, &f);
    for (int i = 0; i < 200 && !f.have; ++i) lcm_handle_timeout(lcm, 10);
    lcm_unsubscribe(lcm, sub);
    if (!f.have) {
      std::fprintf(stderr, "foreign-state: no genuine state on %s within 2 s\n", biped::channels::kState);
      lcm_destroy(lcm);
      return 1;
    }
    s = f.state;
    const bool seq_jump = std::strcmp(argv[3], "seq") == 0, next = std::strcmp(argv[3], "next") == 0;
    s.seq += seq_jump ? (std::int64_t{1} << 40) : 1;
    s.utime += seq_jump || next ? 1000 : 100'000'000'000'000;
  } else {
    s.seq = argc > 3 ? std::atoll(argv[2]) : (std::int64_t{1} << 62);
    s.utime = argc > 3 ? std::atoll(argv[3]) : 100'000'000'000'000;
    s.joint_position[1] = s.joint_position[3] = 0.2;
    s.foot_contact[0] = s.foot_contact[1] = true;
  }
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(s.getEncodedSize()));
  if (keys.count > 0) {
    biped::signMessage(s, *keys.newest(), 1000, biped::realtimeUs(), biped::channels::kState, buf.data(),
                       static_cast<int>(buf.size()));
  } else {
    s.auth = biped_lcm::message_auth_t{};  // unsigned (a copy would otherwise carry the genuine, now wrong, MAC)
    s.encode(buf.data(), 0, static_cast<int>(buf.size()));
  }
  const int rc = lcm_publish(lcm, biped::channels::kState, buf.data(), static_cast<unsigned>(buf.size()));
  lcm_destroy(lcm);
  std::printf("foreign-state: seq %lld utime %lld published (%s)\n", static_cast<long long>(s.seq),
              static_cast<long long>(s.utime), rc == 0 ? "ok" : "failed");
  return rc == 0 ? 0 : 1;
}
