# SPDX-License-Identifier: GPL-3.0-or-later
#------------------------------------------------------------------------------
# Shell functions of the benchmark scripts that run one two-orifice silo
# (silo_case.sh, hele_shaw_schemes.sh).  Source it after etc/bashrc; the
# caller sets 'root' (the repository) and 'script' (its name, for errors).
#------------------------------------------------------------------------------

# copy_silo NAME: a fresh copy of tutorials/silo/twoOrifice in
# benchmarks/_work/NAME, made the working directory
copy_silo() {
    local case="$root/benchmarks/_work/$1"
    rm -rf "$case"; mkdir -p "$(dirname "$case")"
    cp -r "$root/tutorials/silo/twoOrifice" "$case"; cd "$case"
}

# set_entry KEY VALUE FILE: replace the entry 'KEY ...;' of FILE, which
# must exist (a tutorial changed since fails loudly)
set_entry() {
    grep -q "^ *$1 " "$3" \
        || { echo "$script: no entry $1 in $3" >&2; exit 1; }
    sed -i "s/^\( *\)$1 [^;]*;/\1$1 $2;/" "$3"
}

# set_numeric FILE KEY[/KEY...] VALUE: one numerical entry of the case
# in the current folder, over its preset's (silofoam.case --set)
set_numeric() { /usr/bin/python3 -m silofoam.case . --set "$@"; }

# set_scheme SCHEME: an explicit mesh's numerics (silofoam.case --scheme)
set_scheme() { /usr/bin/python3 -m silofoam.case . --scheme "$1"; }

# run_silo LABEL END: mesh, fields, the solver from rest to END; prints
# the wall time and siloFlowRate's Q_hat over t >= min(8, END/2)
run_silo() {
    blockMesh > log.blockMesh; cp -r 0.orig 0; setFields > log.setFields
    local start=$(date +%s)
    granularInterFoam > log.granularInterFoam 2>&1
    echo "$1: wall $(( $(date +%s) - start )) s"
    local skip=$(/usr/bin/python3 -c "print(min(8.0, $2/2))")
    siloFlowRate . --skip "$skip" | grep -v "^wrote "
}
