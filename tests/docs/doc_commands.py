#!/usr/bin/env python3
"""Runs every command line that the README and docs/*.md show in a code block, unless the block is
marked as an example: a fenced block whose info string has the word `example` (```sh example), or
an indented block right after a line `<!-- example -->`. A command block is a fenced block tagged
sh, bash, shell or console, or an indented block whose first line is a `$ ` prompt or starts with a
program (pixsrp, build/apps/pixsrp, mpirun, python3, ...). In a `$ ` block only the prompted lines
run (the rest is their output). Each runs with bash in one scratch folder per page, in which
`build/apps/pixsrp` is the pixsrp under test and `models/` the bundled models, in page order (a
command may read what an earlier one wrote).

    doc_commands.py REPO PIXSRP [--list]
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

PROGRAMS = ("pixsrp", "build/apps/pixsrp", "mpirun", "srun", "sbatch", "python3", "pip", "pixsrp-plot", "scripts/setup.sh", "ctest",
            "cmake", "fuzz/run_fuzz.sh", "kill", "PIXSRP_")


def joined(cmds):
    """Lines ending in a backslash joined to the next, as the shell reads them."""
    out = []
    for c in cmds:
        if out and out[-1].endswith("\\"):
            out[-1] = out[-1][:-1] + " " + c.strip()
        else:
            out.append(c)
    return out


def blocks(text):
    """(line number, marked example, is command block, [command lines]) for each code block."""
    lines = text.split("\n")
    i = 0
    out = []
    while i < len(lines):
        line = lines[i]
        m = re.match(r"^```\s*(\S*)(.*)$", line)
        if m:
            info, rest = m.group(1), m.group(2)
            j = i + 1
            body = []
            while j < len(lines) and not lines[j].startswith("```"):
                body.append(lines[j])
                j += 1
            is_cmd = info in ("sh", "bash", "shell", "console")
            example = "example" in rest.split()
            cmds = []
            if is_cmd:
                prompted = any(b.startswith("$ ") for b in body)
                for b in body:
                    if prompted:
                        if b.startswith("$ "):
                            cmds.append(b[2:])
                    elif b.strip() and not b.lstrip().startswith("#"):
                        cmds.append(b)
            out.append((i + 1, example, is_cmd, joined(cmds)))
            i = j + 1
            continue
        if line.startswith("    ") and (i == 0 or not lines[i - 1].strip()) and not re.match(r"^\s*[-*]|\s*\d+\.", lines[i - 1] if i else ""):
            j = i
            body = []
            while j < len(lines) and (lines[j].startswith("    ") or not lines[j].strip()):
                body.append(lines[j][4:])
                j += 1
            while body and not body[-1].strip():
                body.pop()
            k = i - 1
            while k >= 0 and not lines[k].strip():
                k -= 1
            example = k >= 0 and lines[k].strip() == "<!-- example -->"
            first = body[0] if body else ""
            prompted = first.startswith("$ ")
            is_cmd = prompted or first.startswith(PROGRAMS)
            cmds = [b[2:] for b in body if b.startswith("$ ")] if prompted else ([b for b in body if b.strip() and not b.startswith("#")] if is_cmd else [])
            out.append((i + 1, example, is_cmd, joined(cmds)))
            i = j
            continue
        i += 1
    return out


def main():
    repo, pixsrp = Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve()
    listing = "--list" in sys.argv
    pages = [repo / "README.md"] + sorted((repo / "docs").glob("*.md"))
    failed = ran = marked = 0
    for page in pages:
        work = Path(tempfile.mkdtemp(prefix="pixsrp_docs_"))
        (work / "build" / "apps").mkdir(parents=True)
        os.symlink(pixsrp, work / "build" / "apps" / "pixsrp")
        os.symlink(repo / "models", work / "models")
        os.symlink(repo / "data", work / "data")
        # CI runs as root, which OpenMPI's mpirun refuses unless told.
        env = dict(os.environ, PATH=f"{work / 'build' / 'apps'}:{os.environ['PATH']}", OMPI_ALLOW_RUN_AS_ROOT="1",
                   OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        try:
            for line, example, is_cmd, cmds in blocks(page.read_text()):
                if not is_cmd:
                    continue
                where = f"{page.relative_to(repo)}:{line}"
                if example:
                    marked += len(cmds)
                    if listing:
                        for c in cmds:
                            print(f"example {where}: {c}")
                    continue
                for c in cmds:
                    if listing:
                        print(f"run     {where}: {c}")
                        continue
                    done = subprocess.run(["bash", "-c", c], cwd=work, env=env, capture_output=True, text=True, timeout=600)
                    ran += 1
                    if done.returncode != 0:
                        failed += 1
                        print(f"FAIL {where}: {c}\n  exit {done.returncode}: {(done.stderr or done.stdout).strip()[-400:]}")
        finally:
            shutil.rmtree(work, ignore_errors=True)
    if not listing:
        print(f"docs: {ran} command lines ran, {failed} failed; {marked} marked as examples")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
