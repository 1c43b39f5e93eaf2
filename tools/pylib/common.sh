# Shared by the bash scripts in tools/, sourced as their first step:
#   . "$(dirname "${BASH_SOURCE[0]}")/pylib/common.sh"
# Sets root (the repository) and build_dir (the default build: $BUILD_DIR or build/; a script with
# its own rule sets it again), and defines:
#   netns_available   true when tools/netns-run can make a private network namespace here
#   help_requested "$@" / print_help   -h or --help anywhere before a "--": print the script's
#                     header comment (usage, what it does, exit codes) and exit 0
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build_dir=${BUILD_DIR:-"$root/build"}
# The default LCM bus, from the firmware's own definition (lcmtypes/channels.h, kDefaultUrl).
default_lcm_url=$(sed -n 's/.*kDefaultUrl = "\([^"]*\)".*/\1/p' "$root/lcmtypes/channels.h")

netns_available() { "$root/tools/netns-run" true 2>/dev/null; }

# The comment block after the shebang, without its "# ".
print_help() { sed -n '2,${/^#/!q;s/^# \{0,1\}//;p}' "$0"; }

# Exits 0 after print_help when the first argument asks for help.
help_requested() {
  case "${1:-}" in
    -h | --help) print_help; exit 0 ;;
  esac
}

# Usage error: the message and exit code 2.
usage_error() {
  echo "$(basename "$0"): $*" >&2
  echo "see $(basename "$0") --help" >&2
  exit 2
}
