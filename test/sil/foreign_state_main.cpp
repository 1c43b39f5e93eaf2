// foreign-state: publishes one state from "another publisher" on STATE: seq 2^62 and utime 1e14 us
// by default, joints at a standing pose (finite, in range). The firmware must drop it as
// implausible, count it, and go on with the genuine stream. Usage: foreign-state [URL [SEQ UTIME]]
#include <lcm/lcm.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "biped_lcm/robot_state_t.hpp"
#include "channels.h"

int main(int argc, char** argv) {
  const char* url = argc > 1 ? argv[1] : biped::channels::kDefaultUrl;
  biped_lcm::robot_state_t s{};
  s.seq = argc > 3 ? std::atoll(argv[2]) : (std::int64_t{1} << 62);
  s.utime = argc > 3 ? std::atoll(argv[3]) : 100'000'000'000'000;
  s.joint_position[1] = s.joint_position[3] = 0.2;
  s.foot_contact[0] = s.foot_contact[1] = true;
  lcm_t* lcm = lcm_create(url);
  if (lcm == nullptr) return 1;
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(s.getEncodedSize()));
  s.encode(buf.data(), 0, static_cast<int>(buf.size()));
  const int rc = lcm_publish(lcm, biped::channels::kState, buf.data(), static_cast<unsigned>(buf.size()));
  lcm_destroy(lcm);
  std::printf("foreign-state: seq %lld utime %lld published (%s)\n", static_cast<long long>(s.seq),
              static_cast<long long>(s.utime), rc == 0 ? "ok" : "failed");
  return rc == 0 ? 0 : 1;
}
