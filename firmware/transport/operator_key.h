// The operator's shared keys (docs/safety.md, "Signed operator commands"): a key file holds one
// key, or two during a rotation, each a key id and 32 secret bytes for libsodium's crypto_auth
// (HMAC-SHA-512-256). One line a key, "<key id> <64 hex digits>"; '#' starts a comment.
// A key file must be a regular file that neither its group nor others may read or write (mode
// 0600 or stricter): anything else is refused with an error that says how to fix it.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace biped {

inline constexpr int kOperatorKeyBytes = 32;  // crypto_auth_hmacsha512256_KEYBYTES (checked in the .cpp)
inline constexpr int kMaxOperatorKeys = 2;    // the current key and the next one, during a rotation

struct OperatorKey {
  std::int32_t id = 0;
  std::array<std::uint8_t, kOperatorKeyBytes> bytes{};
};

struct OperatorKeyRing {
  std::array<OperatorKey, kMaxOperatorKeys> keys{};
  int count = 0;
  const OperatorKey* find(std::int32_t id) const {
    for (int i = 0; i < count; ++i)
      if (keys[i].id == id) return &keys[i];
    return nullptr;
  }
  // The key an operator tool signs with by default: the newest (last) one in the file.
  const OperatorKey* newest() const { return count > 0 ? &keys[count - 1] : nullptr; }
  ~OperatorKeyRing();  // wipes the key bytes (sodium_memzero)
};

// $BIPED_OPERATOR_KEY if set, else $XDG_CONFIG_HOME/biped/operator.key, else
// $HOME/.config/biped/operator.key: where the firmware and the operator tools look by default.
std::string defaultOperatorKeyPath();

enum class KeyFileStatus { kOk, kMissing, kError };
// Reads a key file into ring. kMissing (with error set) if the file does not exist; kError for a
// file that is group- or world-accessible, not a regular file, or malformed (duplicate key id,
// more than two keys, a key that is not 64 hex digits).
KeyFileStatus readOperatorKeys(const std::string& path, OperatorKeyRing& ring, std::string& error);

// Writes ring to path with mode 0600 (a temporary file in the same folder, then rename), making
// the parent folder (0700) if needed. Refuses to replace an existing file unless replace is set.
bool writeOperatorKeys(const std::string& path, const OperatorKeyRing& ring, bool replace, std::string& error);

// A new random key (libsodium's crypto_auth_hmacsha512256_keygen).
OperatorKey generateOperatorKey(std::int32_t id);

// sodium_init(), once per process; false if libsodium cannot initialise (no entropy source).
bool initCrypto();

}  // namespace biped
