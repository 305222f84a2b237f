#!/usr/bin/python3
"""Release.ManPages: a man page per CLI command (target man_pages,
cmake/man_pages.sh), each naming its command's options.

usage: man_test.py ADRC MAN_DIR PROJECT_VERSION

The commands are those `adrc --help` lists under "Subcommands:" (not a list
kept here). For adrc.1 and each adrc-<command>.1:
- the page exists, and no page is left of a command the CLI no longer has;
- its .TH names the command, section 1, and the source "adrc PROJECT_VERSION";
- its NAME line is "<command> - ...";
- every option and positional `adrc [<command>] --help` lists (-h, --help,
  --json, FILE, ...) is in the page's text (troff escapes undone), and adrc.1
  names every command and refers to each command's page;
- `man -l` renders it without a warning (when man-db is installed).
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys

problems = []


def fail(msg):
    problems.append(msg)


def sh(*args):
    p = subprocess.run(list(args), capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {p.returncode}\n{p.stderr}")
    return p.stdout


def sections(help_text):
    """{section title: [its entry lines]} of a CLI11 help text."""
    out, cur = {}, None
    for line in help_text.splitlines():
        if re.match(r"^[A-Z][A-Za-z ]*:$", line):
            cur = out.setdefault(line[:-1], [])
        elif not line.startswith(" "):  # a blank line or text ends a section
            cur = None
        elif cur is not None and re.match(r"^  \S", line):
            cur.append(line.strip())
    return out


def names(help_text):
    """The options and positionals a help text lists: -h, --help, FILE, ..."""
    out = []
    s = sections(help_text)
    for entry in s.get("Options", []):
        out += [t for t in entry.split()[0].split(",") if t.startswith("-")]
    for entry in s.get("Positionals", []):
        out.append(entry.split()[0])
    return out


def text_of(troff):
    """The words of a man page, troff's font changes and escapes undone."""
    t = re.sub(r"\\f(\[[^]]*\]|\(..|.)", "", troff)
    t = t.replace("\\-", "-").replace("\\,", "").replace("\\/", "").replace("\\&", "").replace("\\(aq", "'")
    return t


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    adrc, man_dir, version = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3]
    top = sh(adrc, "--help")
    commands = [e.split()[0] for e in sections(top).get("Subcommands", [])]
    if not commands:
        sys.exit("adrc --help lists no subcommands")
    pages = {"adrc": (top, names(top))}
    for c in commands:
        h = sh(adrc, c, "--help")
        pages[f"adrc-{c}"] = (h, names(h))

    found = {p.stem for p in man_dir.glob("*.1")}
    for stale in sorted(found - set(pages)):
        fail(f"{man_dir}/{stale}.1: a page of no command of adrc --help")
    have_man = shutil.which("man") is not None
    for page, (_, opts) in pages.items():
        path = man_dir / f"{page}.1"
        if not path.is_file():
            fail(f"{path}: no such page (target man_pages)")
            continue
        troff = path.read_text(encoding="utf-8")
        th = re.search(r'^\.TH\s+"?([^"\s]+)"?\s+"?(\w+)"?\s+"[^"]*"\s+"([^"]*)"', troff, re.MULTILINE)
        if not th:
            fail(f"{path}: no .TH line")
        else:
            title, section, source = th.groups()
            if text_of(title) != page.upper() or section != "1":
                fail(f"{path}: .TH {title} {section}, expected {page.upper()} 1")
            if source != f"adrc {version}":
                fail(f"{path}: .TH names the source \"{source}\", expected \"adrc {version}\"")
        text = text_of(troff)
        if not re.search(rf"^\.SH NAME\n{re.escape(page)} - \S", text, re.MULTILINE):
            fail(f"{path}: no NAME line \"{page} - ...\"")
        for o in opts:
            if not re.search(rf"(?<![\w-]){re.escape(o)}(?![\w-])", text):
                fail(f"{path}: does not name {o} (listed by adrc {page[5:]} --help)".replace("adrc  ", "adrc "))
        if page == "adrc":
            for c in commands:
                if not re.search(rf"^\.BR adrc-{re.escape(c)} \(1\)", text, re.MULTILINE):
                    fail(f"{path}: SEE ALSO does not refer to adrc-{c}(1)")
                if not re.search(rf"(?<![\w-]){re.escape(c)}(?![\w-])", text):
                    fail(f"{path}: does not name the command {c}")
        if have_man:
            r = subprocess.run(["man", "--warnings", "-l", str(path)], capture_output=True, text=True,
                               env=dict(os.environ, MANWIDTH="100", MAN_KEEP_FORMATTING="0"), timeout=60)
            if r.returncode != 0 or r.stderr.strip() or page.upper() not in r.stdout:
                fail(f"man -l {path}: exit {r.returncode}: {r.stderr.strip()[:500]}")
    if problems:
        print("\n".join(f"FAIL: {p}" for p in problems))
        sys.exit(1)
    n = sum(len(o) for _, o in pages.values())
    print(f"{len(pages)} man pages (adrc and {', '.join(commands)}) name their {n} options"
          + ("; man -l renders each without a warning" if have_man else "; man is not installed: not rendered"))


if __name__ == "__main__":
    main()
