#!/bin/sh
# A man page per command of the CLI, made by help2man from the CLI's own help
# (cmake/man_pages.cmake runs this at build time; docs in its header).
#
#   man_pages.sh ADRC HELP2MAN OUT_DIR
#
# Writes OUT_DIR/adrc.1 and OUT_DIR/adrc-<command>.1 for each command that
# `adrc --help` lists under "Subcommands:" (so a new command gets its page with
# no change here), and removes the pages of commands no longer listed. The
# version is the one `adrc --version` prints. A command's page is help2man's
# reading of `adrc <command> --help`, run through a wrapper script adrc-<command>
# (help2man runs one program; a subcommand has no --version of its own, so its
# version is given with --version-string).
set -eu
if [ $# -ne 3 ]; then
  echo "usage: $0 ADRC HELP2MAN OUT_DIR" >&2
  exit 2
fi
adrc=$1 help2man=$2 out=$3
work=$out/.work
rm -rf "$work"
mkdir -p "$work" "$out"

"$adrc" --help >"$work/help.txt"
version=$("$adrc" --version | sed -n '1s/^adrc //p')
if [ -z "$version" ]; then
  echo "$0: '$adrc --version' did not print 'adrc VERSION'" >&2
  exit 1
fi
# "Subcommands:" lists "  NAME   DESCRIPTION", a long description going on
# in more deeply indented lines: NAME<TAB>DESCRIPTION per command.
awk '
  /^Subcommands:/ { on = 1; next }
  on && /^[^ ]/ { on = 0 }
  on && /^  [^ ]/ { if (n != "") print n "\t" d; n = $1; sub(/^  [^ ]+ */, ""); d = $0; next }
  on && /^   / { sub(/^ +/, ""); d = (d == "" ? $0 : d " " $0) }
  END { if (n != "") print n "\t" d }
' "$work/help.txt" >"$work/commands.tsv"
if [ ! -s "$work/commands.tsv" ]; then
  echo "$0: '$adrc --help' lists no subcommands" >&2
  exit 1
fi
# The program's one-line summary: the first line of its help, "adrc: X, ...".
summary=$(sed -n '1s/^adrc: \([^,.]*\).*/\1/p' "$work/help.txt")

rm -f "$out"/adrc.1 "$out"/adrc-*.1
{
  echo "[SEE ALSO]"
  cut -f1 "$work/commands.tsv" | sed 's/.*/.BR adrc\\-& (1),/; $s/,$//'
  echo ".PP"
  echo "The documentation (README.md and docs/) is in adrc's source tree."
} >"$work/adrc.h2m"
"$help2man" --no-info --section=1 --manual="User Commands" --source="adrc $version" \
  --name="${summary:-Active Disturbance Rejection Control}" --include="$work/adrc.h2m" \
  --output="$out/adrc.1" "$adrc"

tab=$(printf '\t')
while IFS="$tab" read -r cmd desc; do
  wrapper=$work/adrc-$cmd
  printf '#!/bin/sh\nexec "%s" %s "$@"\n' "$adrc" "$cmd" >"$wrapper"
  chmod +x "$wrapper"
  printf '[SEE ALSO]\n.BR adrc (1)\n' >"$work/$cmd.h2m"
  "$help2man" --no-info --section=1 --manual="User Commands" --source="adrc $version" \
    --version-string="$version" --name="$desc" --include="$work/$cmd.h2m" \
    --output="$out/adrc-$cmd.1" "$wrapper"
done <"$work/commands.tsv"
n=$(wc -l <"$work/commands.tsv")
rm -rf "$work"
echo "man pages: adrc.1 and $n command pages (adrc $version) in $out"
