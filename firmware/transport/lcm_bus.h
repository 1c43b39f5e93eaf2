// Opening the bus: the one place every program of ours does it (firmware, plant, recorder, tools).
#pragma once

#include <lcm/lcm.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <cstdio>
#include <cstring>

namespace biped {

// lcm_create, and on tcpq:// (tools/sil's fallback through LCM's TCP hub when no private network
// namespace can be made) TCP_NODELAY on the hub connection: LCM 1.3's tcpq client writes each
// message as five small writes, and with Nagle's algorithm every message then waited for the
// previous one's delayed ACK (40 ms): a lockstep SIL ran at 0.011x real time. A connection LCM
// makes again after losing the hub does not get it.
inline lcm_t* openLcmBus(const char* url) {
  lcm_t* lcm = lcm_create(url);
  if (lcm != nullptr && url != nullptr && std::strncmp(url, "tcpq://", 7) == 0) {
    const int fd = lcm_get_fileno(lcm);  // tcpq: the TCP socket itself (udpm would make its receive side)
    const int one = 1;
    if (fd < 0 || setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one) != 0)
      std::fprintf(stderr, "LCM %s: not connected to the hub yet, or TCP_NODELAY refused: messages may wait 40 ms each\n", url);
  }
  return lcm;
}

}  // namespace biped
