#!/bin/sh
# deps.sh: make sure the Debian packages the build needs are installed.
#
# Usage: tools/deps.sh STAMP LISTFILE...
# Each LISTFILE holds package names, one a line, with # comments.  Missing
# packages are installed with apt-get when running as root (or through sudo);
# otherwise the script says what to install and fails.  STAMP is touched on
# success so that make runs this only when a list changes.
set -eu
stamp=$1
shift
pkgs=$(cat "$@" | sed 's/#.*//' | tr -s ' \t' '\n\n' | grep -v '^$' | sort -u)
missing=""
for p in $pkgs; do
    status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
    case "$status" in
    *"install ok installed"*) ;;
    *) missing="$missing $p" ;;
    esac
done
if [ -n "$missing" ]; then
    echo "deps: installing missing Debian packages:$missing" >&2
    if [ "$(id -u)" = 0 ]; then
        sudo=""
    elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
        sudo="sudo -n"
    else
        echo "deps: cannot install (not root, no sudo); run as root:" >&2
        echo "      apt-get install$missing" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    # A fresh machine has no package lists yet; a stale one may lack a package.
    if ! $sudo apt-get install -y --no-install-recommends $missing >&2; then
        $sudo apt-get update >&2
        $sudo apt-get install -y --no-install-recommends $missing >&2
    fi
fi
# The locale tests run under de_DE.UTF-8 (decimal comma): make sure it exists.
if ! locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
    if [ "$(id -u)" = 0 ] && command -v localedef >/dev/null 2>&1; then
        echo "deps: generating the de_DE.UTF-8 locale for the tests" >&2
        localedef -i de_DE -f UTF-8 de_DE.UTF-8 >&2 || true
    fi
fi
mkdir -p "$(dirname "$stamp")"
touch "$stamp"
