#!/usr/bin/env python3
"""The man page's subcommand sections and the bash completion of impctl, both read from its
--help (so neither can fall behind the command line).

    tools/cli_extras.py IMPCTL OUT_DIR   # writes OUT_DIR/impctl.h2m (help2man --include) and OUT_DIR/impctl.bash
"""
import os
import re
import subprocess
import sys


def help_text(impctl, *args):
    return subprocess.run([impctl, *args, "--help"], capture_output=True, text=True, check=True).stdout


def subcommands(main_help):
    """The names under "Subcommands:" of the main help."""
    names, inside = [], False
    for line in main_help.splitlines():
        if line.startswith("Subcommands:"):
            inside = True
            continue
        if inside:
            m = re.match(r"^  (\w+)\s", line)
            if m:
                names.append(m.group(1))
            elif line and not line.startswith(" "):
                break
    return names


def options(sub_help):
    """Every long and short option of a subcommand's help ("  -h,--help   Print ...")."""
    found = []
    for line in sub_help.splitlines():
        m = re.match(r"^  ((?:-\w,)?--[\w-]+)", line)
        if m:
            found += m.group(1).split(",")
    return found


def man_include(impctl, names):
    out = ["[DESCRIPTION]", "impctl implements DB-IC, PB-IC and IM-IC after Valency & Zacksenhouse (2003):",
           "their 1-D analysis, contact simulations, sweeps, tuning, and robot models from URDF and MJCF.",
           "The documentation is in /usr/share/doc/impctl and the shipped scenarios in /usr/share/impctl.", ""]
    out.append("[SUBCOMMANDS]")
    for name in names:
        text = help_text(impctl, name).replace("\\", "\\\\")
        text = re.sub(r"^Usage: \S+", "Usage: impctl", text, flags=re.M)
        out += [f".SS {name}", ".nf", *[("\\&" + l if l.startswith((".", "'")) else l) for l in text.splitlines()], ".fi", ""]
    out += ["[EXIT STATUS]", "0 success, 2 bad input (every problem is printed, one per line), 3 an output could",
            "not be written (nothing partial is left under its name), 1 internal error, 130 or 143 interrupted.", ""]
    return "\n".join(out) + "\n"


def completion(names, opts):
    """A bash function: the subcommands first, then a subcommand's options for a word that starts
    with "-", and file names for any other (scenarios, models, CSV files)."""
    lines = ["# bash completion for impctl, generated from its --help by tools/cli_extras.py",
             "_impctl() {",
             "  local cur=${COMP_WORDS[COMP_CWORD]} sub=${COMP_WORDS[1]:-} words",
             "  if [[ $COMP_CWORD -eq 1 ]]; then",
             f"    COMPREPLY=($(compgen -W \"{' '.join(names)} --help --version\" -- \"$cur\"))",
             "    return",
             "  fi",
             "  case $sub in"]
    for name in names:
        lines.append(f"    {name}) words=\"{' '.join(opts[name])}\" ;;")
    lines += ["    *) return ;;",
              "  esac",
              "  if [[ $cur == -* ]]; then",
              "    COMPREPLY=($(compgen -W \"$words\" -- \"$cur\"))",
              "  else",
              "    COMPREPLY=($(compgen -f -- \"$cur\"))",
              "  fi",
              "}",
              "complete -o filenames -F _impctl impctl"]
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    impctl, out = sys.argv[1:]
    names = subcommands(help_text(impctl))
    if not names:
        print("tools/cli_extras.py: no subcommands in impctl --help", file=sys.stderr)
        return 1
    opts = {n: options(help_text(impctl, n)) for n in names}
    os.makedirs(out, exist_ok=True)
    for file, text in (("impctl.h2m", man_include(impctl, names)), ("impctl.bash", completion(names, opts))):
        tmp = os.path.join(out, file + ".part")
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, os.path.join(out, file))
    return 0


if __name__ == "__main__":
    sys.exit(main())
