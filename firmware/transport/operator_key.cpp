#include "transport/operator_key.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace biped {

static_assert(kOperatorKeyBytes == crypto_auth_hmacsha512256_KEYBYTES, "key size is crypto_auth's");

OperatorKeyRing::~OperatorKeyRing() { sodium_memzero(keys.data(), sizeof keys); }

bool initCrypto() { return sodium_init() >= 0; }

std::string defaultOperatorKeyPath() {
  if (const char* p = std::getenv("BIPED_OPERATOR_KEY"); p != nullptr && *p) return p;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x != nullptr && *x) return std::string(x) + "/biped/operator.key";
  const char* home = std::getenv("HOME");
  return std::string(home != nullptr && *home ? home : ".") + "/.config/biped/operator.key";
}

namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool parseKeyLine(const std::string& line, OperatorKey& key) {
  std::istringstream in(line);
  long long id = 0;
  std::string hex, extra;
  if (!(in >> id >> hex) || (in >> extra) || id < 0 || id > 0x7fffffff || hex.size() != 2 * kOperatorKeyBytes)
    return false;
  key.id = static_cast<std::int32_t>(id);
  for (int i = 0; i < kOperatorKeyBytes; ++i) {
    const int hi = hexDigit(hex[2 * i]), lo = hexDigit(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    key.bytes[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  sodium_memzero(hex.data(), hex.size());
  return true;
}

}  // namespace

KeyFileStatus readOperatorKeys(const std::string& path, OperatorKeyRing& ring, std::string& error) {
  ring.count = 0;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) {
    const int e = errno;
    error = "cannot open operator key file " + path + ": " + std::strerror(e);
    return e == ENOENT ? KeyFileStatus::kMissing : KeyFileStatus::kError;
  }
  struct stat st{};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    error = "operator key file " + path + " is not a regular file";
    return KeyFileStatus::kError;
  }
  if ((st.st_mode & 077) != 0) {
    ::close(fd);
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    error = "operator key file " + path + " has mode " + mode +
            ": its group or others may read or write it, so the key is not secret; refusing it (chmod 600 " + path +
            ", or make a new key with firmware-keygen)";
    return KeyFileStatus::kError;
  }
  std::string text;
  char buf[512];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  ::close(fd);
  sodium_memzero(buf, sizeof buf);
  std::istringstream lines(text);
  std::string line;
  int line_no = 0;
  bool ok = true;
  while (ok && std::getline(lines, line)) {
    ++line_no;
    const std::size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') continue;
    OperatorKey key;
    if (!parseKeyLine(line, key)) {
      error = path + ":" + std::to_string(line_no) + ": not a key line (\"<key id> <64 hex digits>\")";
      ok = false;
    } else if (ring.find(key.id) != nullptr) {
      error = path + ":" + std::to_string(line_no) + ": key id " + std::to_string(key.id) + " appears twice";
      ok = false;
    } else if (ring.count == kMaxOperatorKeys) {
      error = path + ": more than " + std::to_string(kMaxOperatorKeys) +
              " keys (the current one and the next, during a rotation)";
      ok = false;
    } else {
      ring.keys[ring.count++] = key;
    }
    sodium_memzero(key.bytes.data(), key.bytes.size());
    sodium_memzero(line.data(), line.size());
  }
  sodium_memzero(text.data(), text.size());
  if (ok && ring.count == 0) {
    error = path + ": no key in it";
    ok = false;
  }
  if (!ok) {
    sodium_memzero(ring.keys.data(), sizeof ring.keys);
    ring.count = 0;
    return KeyFileStatus::kError;
  }
  return KeyFileStatus::kOk;
}

bool writeOperatorKeys(const std::string& path, const OperatorKeyRing& ring, bool replace, std::string& error) {
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) {
    error = "cannot make " + dir + ": " + std::strerror(errno);
    return false;
  }
  if (!replace && ::access(path.c_str(), F_OK) == 0) {
    error = path + " exists (--force replaces it, --add adds a key to it for a rotation)";
    return false;
  }
  std::string tmp = path + ".XXXXXX";
  const int fd = ::mkstemp(tmp.data());  // mode 0600
  if (fd < 0) {
    error = "cannot create a file next to " + path + ": " + std::strerror(errno);
    return false;
  }
  std::string text = "# biped operator key file (firmware-keygen): key id, then 32 secret bytes in hex. Mode 0600.\n";
  for (int i = 0; i < ring.count; ++i) {
    text += std::to_string(ring.keys[i].id) + " ";
    for (const std::uint8_t b : ring.keys[i].bytes) {
      static const char* kHex = "0123456789abcdef";
      text += kHex[b >> 4];
      text += kHex[b & 15];
    }
    text += "\n";
  }
  bool ok = ::fchmod(fd, 0600) == 0 && ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) &&
            ::fsync(fd) == 0;
  sodium_memzero(text.data(), text.size());
  ok = (::close(fd) == 0) && ok;
  if (ok && ::rename(tmp.c_str(), path.c_str()) != 0) ok = false;
  if (!ok) {
    error = "cannot write " + path + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
  }
  return ok;
}

OperatorKey generateOperatorKey(std::int32_t id) {
  OperatorKey k;
  k.id = id;
  crypto_auth_hmacsha512256_keygen(k.bytes.data());
  return k;
}

}  // namespace biped
