# SPDX-License-Identifier: GPL-3.0-or-later
"""The set-up is complete before the first compile.

etc/checkSourceTree must flag a source tree whose lnInclude folders are
half made (what a racing or interrupted wmakeLnIncludeAll leaves) and
repair it; `etc/bootstrap -check` must pass on the tree this build used.
A fake tree makes the failure cases without touching the real one.
"""

import os
import subprocess

import pytest

from conftest import ROOT

CHECK = os.path.join(ROOT, "etc", "checkSourceTree")


def run(*args):
    return subprocess.run(list(args), capture_output=True, text=True)


def fake_tree(tmp_path):
    """src/ with two libraries (one nested in a plain folder) and one
    folder that is not a library."""
    src = tmp_path / "src"
    for lib, files in {"libA": ["a.H", "a.C", "sub/b.H", "sub/deep/c.hpp"],
                       "group/libB": ["d.H", "e.h"]}.items():
        (src / lib / "Make").mkdir(parents=True)
        (src / lib / "Make" / "files").write_text(
            "x.C\n\nLIB = $(FOAM_LIBBIN)/lib%s\n" % os.path.basename(lib))
        for f in files:
            (src / lib / f).parent.mkdir(parents=True, exist_ok=True)
            (src / lib / f).write_text("// " + f + "\n")
    (src / "notALib" / "Make").mkdir(parents=True)
    (src / "notALib" / "Make" / "files").write_text("x.C\nEXE = x\n")
    (src / "notALib" / "x.H").write_text("")
    return src


def link_all(src):
    for lib in ("libA", "group/libB"):
        inc = src / lib / "lnInclude"
        inc.mkdir()
        for dirpath, dirnames, filenames in os.walk(src / lib):
            dirnames[:] = [d for d in dirnames if d not in ("lnInclude", "Make")]
            for f in filenames:
                os.symlink(os.path.join(dirpath, f), inc / f)


def test_complete_tree_passes(tmp_path):
    src = fake_tree(tmp_path)
    link_all(src)
    r = run(CHECK, str(src))
    assert r.returncode == 0, r.stderr
    assert "2 libraries, every lnInclude complete" in r.stdout


@pytest.mark.parametrize("damage", ["missing-link", "no-lnInclude",
                                    "dangling-link", "empty-lnInclude"])
def test_half_made_tree_fails_and_is_repaired(tmp_path, damage):
    src = fake_tree(tmp_path)
    link_all(src)
    if damage == "missing-link":           # a racing -j run stopped early
        os.remove(src / "libA" / "lnInclude" / "c.hpp")
    elif damage == "no-lnInclude":
        for f in os.listdir(src / "group/libB/lnInclude"):
            os.remove(src / "group/libB/lnInclude" / f)
        os.rmdir(src / "group/libB/lnInclude")
    elif damage == "dangling-link":
        os.symlink(str(src / "libA" / "gone.H"), src / "libA/lnInclude/gone.H")
    else:                                  # interrupted right after mkdir
        for f in os.listdir(src / "libA/lnInclude"):
            os.remove(src / "libA/lnInclude" / f)

    r = run(CHECK, str(src))
    assert r.returncode == 1
    assert "incomplete lnInclude in 1 of 2 libraries" in r.stderr
    lib = "group/libB" if damage == "no-lnInclude" else "libA"
    assert str(src / lib) in r.stderr

    r = run(CHECK, "-repair", str(src))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "relinking 1 of 2 libraries" in r.stdout
    assert run(CHECK, str(src)).returncode == 0
    assert sorted(os.listdir(src / "libA" / "lnInclude")) == \
        ["a.C", "a.H", "b.H", "c.hpp"]


def test_no_library_is_an_error(tmp_path):
    (tmp_path / "src").mkdir()
    r = run(CHECK, str(tmp_path / "src"))
    assert r.returncode == 1
    assert "no libraries" in r.stderr


def test_bootstrap_check_passes_on_this_build():
    r = run(os.path.join(ROOT, "etc", "bootstrap"), "-check")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "ready" in r.stdout or "nothing to install" in r.stdout


def test_every_project_include_resolves():
    """Each #include of the project's C++ sources is found in its own
    folder tree or in an include folder its Make/options names: the first
    compile cannot stop at a missing header."""
    import re
    src = os.environ["FOAM_SRC"]
    unresolved = []
    for build in ["src/granularRheology",
                  "applications/solvers/granularInterFoam"] + \
            ["applications/utilities/" + u for u in
             os.listdir(os.path.join(ROOT, "applications/utilities"))]:
        top = os.path.join(ROOT, build)
        options = open(os.path.join(top, "Make", "options")).read()
        dirs = [p.replace("$(LIB_SRC)", src)
                        .replace("$(SILOFOAM_DIR)", ROOT)
                        .replace("$(FOAM_SOLVERS)", os.environ["FOAM_SOLVERS"])
                for p in re.findall(r"-I(\S+)", options)]
        dirs = [d if os.path.isabs(d) else os.path.join(top, d) for d in dirs]
        dirs += [os.path.join(src, "OpenFOAM", "lnInclude"),
                 os.path.join(src, "OSspecific", "POSIX", "lnInclude")]
        for dirpath, _, filenames in os.walk(top):
            if "lnInclude" in dirpath or "Make" in dirpath:
                continue
            for f in filenames:
                if not f.endswith((".C", ".H")):
                    continue
                text = open(os.path.join(dirpath, f)).read()
                for inc in re.findall(r'^\s*#\s*include\s+"([^"]+)"', text,
                                      re.M):
                    here = [dirpath, top] + dirs
                    if not any(os.path.exists(os.path.join(d, inc))
                               for d in here) and \
                            not any(inc in fs for _, _, fs in os.walk(top)):
                        unresolved.append("%s: %s" % (f, inc))
    assert not unresolved, unresolved


def environment_kind(env_lines, tmp_path):
    """(SILOFOAM_FOAM_KIND, WM_PROJECT_DIR) after env_lines and sourcing
    etc/bashrc, in a clean bash."""
    script = "\n".join(env_lines + [
        ". %s/etc/bashrc" % ROOT,
        'echo "$SILOFOAM_FOAM_KIND $WM_PROJECT_DIR"'])
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("WM_", "FOAM_", "SILOFOAM_"))
           and k not in ("LIB_SRC",)}
    env["PATH"] = "/usr/bin:/bin"
    env["HOME"] = os.environ.get("HOME", str(tmp_path))
    if "SILOFOAM_CACHE" in os.environ:
        env["SILOFOAM_CACHE"] = os.environ["SILOFOAM_CACHE"]
    p = subprocess.run(["bash", "-c", script], capture_output=True,
                       text=True, env=env)
    assert p.returncode == 0, p.stderr
    return p.stdout.split()


def test_a_sourced_openfoam_is_used(tmp_path):
    """A user's own OpenFOAM (WM_PROJECT_DIR with lnInclude folders, wmake
    on PATH: any ESI release sourced from its etc/bashrc) is used as it
    is; sourcing etc/bashrc twice in Debian's case stays on Debian's tree,
    and a user's OpenFOAM sourced after it wins."""
    foam = tmp_path / "OpenFOAM-v2412"
    (foam / "src" / "OpenFOAM" / "lnInclude").mkdir(parents=True)
    (foam / "wmake").mkdir()
    wmake = foam / "wmake" / "wmake"
    wmake.write_text("#!/bin/sh\n")
    wmake.chmod(0o755)
    user = ["export WM_PROJECT_DIR=%s" % foam,
            "export PATH=%s:$PATH" % (foam / "wmake")]
    assert environment_kind(user, tmp_path) == ["full", str(foam)]
    kind, tree = environment_kind([". %s/etc/bashrc" % ROOT], tmp_path)
    assert kind == "debian" and "openfoam-1912" in tree
    assert environment_kind([". %s/etc/bashrc" % ROOT] + user,
                            tmp_path) == ["full", str(foam)]
