#!/usr/bin/env python3
"""Does the .deb declare what building against it reads? (tests/consumer/deb-check)

    deb_depends.py ADRC.deb CONSUMER_BUILD_DIR

Collects the files a consumer's build read from the system: the headers its
objects depend on (ninja -t deps), the libraries on its link lines (ninja -t
commands) and the CMake packages, libraries and programs its configure found
(CMakeCache.txt). dpkg -S names each file's package (following a symbolic link
whose own path no package owns, as the alternatives' liblapack.so). Every such
package must be declared in the .deb's Depends, or be a direct dependency of a
declared one (libboost-dev -> libboost1.74-dev), or provide a declared name (libatlas-base-dev
provides liblapack.so of "liblapack-dev | liblapack.so"), or be the compiler's own
(libc6-dev, libstdc++-12-dev, ...). Exits 1 naming each package that is not,
and the files it owns."""
import os
import re
import subprocess
import sys

# The toolchain a C++ consumer has anyway: not adrc's to declare.
TOOLCHAIN = re.compile(r"^(libc6-dev|libc-dev-bin|linux-libc-dev|libcrypt-dev|libnsl-dev|libtirpc-dev|"
                       r"libstdc\+\+-\d+-dev|libgcc-\d+-dev|g\+\+(-\d+)?|gcc(-\d+)?|cpp(-\d+)?|binutils.*)$")
CACHE_ENTRY = re.compile(r"^(?!CMAKE_)(\w+_(DIR|LIBRARY|EXECUTABLE)|pkgcfg_lib_\w+):(PATH|FILEPATH)=(/.+)$")


def run(*cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def names(field):
    """Package names of a Depends field, alternatives included, versions dropped."""
    out = set()
    for alternative in re.split(r"[,|]", field):
        name = alternative.strip().split(" ")[0].split(":")[0]
        if name:
            out.add(name)
    return out


def used_files(build):
    files = set()
    for line in run("ninja", "-C", build, "-t", "deps").splitlines():
        if line.startswith("    /"):
            files.add(line.strip())
    for line in run("ninja", "-C", build, "-t", "commands").splitlines():
        for token in line.split():
            if token.startswith("/") and re.search(r"\.(so(\.[\d.]+)?|a)$", token):
                files.add(token)
    with open(os.path.join(build, "CMakeCache.txt")) as cache:
        for line in cache:
            m = CACHE_ENTRY.match(line.strip())
            if not m or not os.path.exists(m.group(4)) or m.group(1) == "adrc_DIR":
                continue
            path = m.group(4)
            if os.path.isdir(path):  # a CMake package: its config file
                configs = [f for f in sorted(os.listdir(path)) if f.lower().endswith("config.cmake")]
                if not configs:
                    continue
                path = os.path.join(path, configs[0])
            files.add(path)
    # The system's files; the project's own and adrc's build tree are not a package's.
    return {f for f in files if f.startswith(("/usr/", "/lib", "/etc/"))}


def owners(files):
    """{file: package}; follows symbolic links no package owns."""
    found, todo = {}, {f: f for f in files}
    for _ in range(8):
        if not todo:
            break
        res = subprocess.run(["dpkg-query", "-S", *sorted(set(todo.values()))], capture_output=True, text=True)
        owner_of = {}
        for line in res.stdout.splitlines():
            if line.startswith("diversion "):
                continue
            pkgs, _, path = line.partition(": ")
            owner_of[path] = pkgs.split(",")[0].split(":")[0].strip()
        following = {}
        for orig, path in todo.items():
            if path in owner_of:
                found[orig] = owner_of[path]
            elif os.path.islink(path):
                following[orig] = os.path.normpath(os.path.join(os.path.dirname(path), os.readlink(path)))
            else:
                found[orig] = None
        todo = following
    return found


def field(pkg, name):
    """A field of an installed package ("" if it is not installed)."""
    res = subprocess.run(["dpkg-query", "-W", "-f=${" + name + "}", pkg], capture_output=True, text=True)
    return res.stdout if res.returncode == 0 else ""


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    deb, build = sys.argv[1:]
    declared = names(run("dpkg-deb", "-f", deb, "Depends"))
    covered = set(declared)
    for pkg in declared:
        covered |= names(field(pkg, "Depends") + "," + field(pkg, "Pre-Depends"))
    by_package = {}
    for f, pkg in owners(used_files(build)).items():
        by_package.setdefault(pkg, []).append(f)
    missing = []
    for pkg in sorted(by_package, key=str):
        if pkg == "adrc" or (pkg and TOOLCHAIN.match(pkg)):
            continue
        if pkg in declared:
            how = "declared"
        elif pkg in covered:
            how = "through a declared package"
        elif pkg and names(field(pkg, "Provides")) & declared:
            how = "provides " + ", ".join(sorted(names(field(pkg, "Provides")) & declared))
        else:
            how = "NOT DECLARED"
        print(f"deb_depends: {pkg or '(no package)'}: {len(by_package[pkg])} files read; {how}")
        if how == "NOT DECLARED":
            missing.append(pkg or "(no package)")
            for f in sorted(by_package[pkg])[:5]:
                print(f"    {f}")
    if missing:
        print(f"deb_depends: {deb}: Depends lacks {', '.join(missing)}")
        return 1
    print(f"deb_depends: every package the consumer's build read is in {os.path.basename(deb)}'s Depends")
    return 0


if __name__ == "__main__":
    sys.exit(main())
