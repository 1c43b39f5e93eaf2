// The most payload candidates the supervisor runs at once (bank401: one a gram of [0, 400] g).
#pragma once

namespace biped {

inline constexpr int kMaxCandidates = 401;

}  // namespace biped
