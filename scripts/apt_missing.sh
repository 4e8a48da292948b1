# Sourced by deps.sh and deps-peers.sh: installs, with apt-get as root, those of the named
# Debian packages that are missing, and nothing (no network) when all are present.
#   install_missing TAG [apt-get install option …] -- PACKAGE …
install_missing() {
  local tag=$1
  shift
  local options=()
  while [ "$1" != "--" ]; do options+=("$1"); shift; done
  shift
  local missing=() p
  for p in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "$tag: all $# Debian packages present"
    return 0
  fi
  echo "$tag: missing Debian packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "$tag: not root; install them with: sudo apt-get install ${missing[*]}" >&2
    return 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${options[@]}" "${missing[@]}"
  echo "$tag: installed ${missing[*]}"
}
