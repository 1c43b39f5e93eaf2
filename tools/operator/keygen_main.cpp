// firmware-keygen: makes the operator's key file (mode 0600) for signed operator commands
// (docs/safety.md, "Signed operator commands"), or adds a second key to it for a rotation, or
// drops the old one after it. The same file goes to the robot (firmware --key-file) and to the
// operator's tools (firmware-arm --key-file).
// Exit codes: 0 written, 1 failure (file exists, unsafe, unwritable), 2 usage.
#include <iostream>
#include <string>

#include "transport/operator_key.h"
#include "common/cli_args.h"

namespace {

int usage(const std::string& m) {
  std::cerr << "firmware-keygen: " << m << "\n";
  return biped::cli::kExitUsage;
}

int fail(const std::string& m) {
  std::cerr << "firmware-keygen: " << m << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace biped;
  cli::Args args({{"out", true, "the key file (default $BIPED_OPERATOR_KEY, else ~/.config/biped/operator.key)", "FILE"},
                  {"key-id", true, "id of the new key (default 1; with --add: one above the file's newest)", "N"},
                  {"force", false, "replace an existing file with a file holding only the new key", ""},
                  {"add", false, "rotation: add a new key to a file that holds one (firmware and tools accept both)", ""},
                  {"drop", true, "rotation done: remove the key with this id from the file (one must remain)", "N"},
                  {"help", false, "show this help", ""}});
  if (!args.parse(argc, argv)) {
    std::cerr << "firmware-keygen: " << args.error() << "\n";
    return cli::kExitUsage;
  }
  if (args.has("help")) {
    std::cout << args.usage("firmware-keygen",
                            "Writes a new random 32-byte key for libsodium's crypto_auth (HMAC-SHA-512-256) to a key\n"
                            "file of mode 0600. A rotation: --add (both keys accepted), give the operators the new\n"
                            "file, then --drop the old id.\n"
                            "Exit codes: 0 written, 1 failure, 2 usage.");
    return 0;
  }
  double id = 0, drop = -1;
  if (!args.number("drop", -1, drop) || !args.number("key-id", 0, id)) {
    std::cerr << "firmware-keygen: " << args.error() << "\n";
    return cli::kExitUsage;
  }
  const int modes = (args.has("force") ? 1 : 0) + (args.has("add") ? 1 : 0) + (args.has("drop") ? 1 : 0);
  if (modes > 1) return usage("--force, --add and --drop exclude each other");
  if (id < 0 || id > 0x7fffffff || id != static_cast<std::int32_t>(id) || drop < -1 || drop > 0x7fffffff ||
      drop != static_cast<std::int32_t>(drop))
    return usage("key ids are integers in [0, 2^31)");
  if (!initCrypto()) return fail("libsodium cannot initialise");
  const std::string path = args.string("out", defaultOperatorKeyPath());
  std::string error;
  OperatorKeyRing ring;
  if (args.has("add") || args.has("drop")) {
    if (readOperatorKeys(path, ring, error) != KeyFileStatus::kOk) return fail(error);
  }
  if (args.has("drop")) {
    const OperatorKey* k = ring.find(static_cast<std::int32_t>(drop));
    if (k == nullptr) return fail("no key id " + std::to_string(static_cast<int>(drop)) + " in " + path);
    if (ring.count == 1)
      return fail("key id " + std::to_string(static_cast<int>(drop)) + " is the only key in " + path);
    if (k == &ring.keys[0]) ring.keys[0] = ring.keys[1];
    ring.count = 1;
    if (!writeOperatorKeys(path, ring, true, error)) return fail(error);
    std::cout << "firmware-keygen: " << path << " now holds key id " << ring.keys[0].id << " only\n";
    return 0;
  }
  if (args.has("add")) {
    if (ring.count >= kMaxOperatorKeys)
      return fail(path + " already holds two keys: finish that rotation first (--drop the old id)");
    const std::int32_t new_id = args.has("key-id") ? static_cast<std::int32_t>(id) : ring.keys[ring.count - 1].id + 1;
    if (ring.find(new_id) != nullptr) return fail("key id " + std::to_string(new_id) + " is already in " + path);
    ring.keys[ring.count++] = generateOperatorKey(new_id);
  } else {
    ring.keys[0] = generateOperatorKey(args.has("key-id") ? static_cast<std::int32_t>(id) : 1);
    ring.count = 1;
  }
  if (!writeOperatorKeys(path, ring, args.has("force") || args.has("add"), error)) return fail(error);
  std::cout << "firmware-keygen: wrote " << path << " (mode 0600), key id";
  for (int i = 0; i < ring.count; ++i) std::cout << (i ? ", " : " ") << ring.keys[i].id;
  std::cout << "\n";
  return 0;
}
