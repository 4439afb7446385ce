#!/bin/sh
# test_header_names.sh - every public function's parameters have the same
# names in its declaration and its definition (what a reader of either
# sees), and every declared function is defined.
# usage: tests/test_header_names.sh [HEADER]
h=${1:-ambshadow.h}
awk '
function names(params,   n, parts, i, p, out) {
    n = split(params, parts, ",")
    out = ""
    for (i = 1; i <= n; ++i) {
        p = parts[i]
        gsub(/\[[^]]*\]/, "", p)
        gsub(/[ \t]+$/, "", p)
        if (p ~ /^[ \t]*void[ \t]*$/ || p ~ /^[ \t]*$/) continue
        match(p, /[A-Za-z_][A-Za-z0-9_]*$/)
        out = out " " substr(p, RSTART, RLENGTH)
    }
    return out
}
/^AMBSHADOW_DEF / { buf = ""; on = 1 }
on {
    buf = buf " " $0
    if (buf ~ /\)[ \t]*[;{]/) {
        on = 0
        match(buf, /ambs_[a-z0-9_]+[ \t]*\(/)
        name = substr(buf, RSTART, RLENGTH); sub(/[ \t]*\($/, "", name)
        rest = substr(buf, RSTART + RLENGTH)
        match(rest, /\)[ \t]*[;{]/) # the parameters end at the first ") ;" or ") {"
        params = substr(rest, 1, RSTART - 1)
        if (substr(rest, RSTART + RLENGTH - 1, 1) == ";") decl[name] = names(params); else def[name] = names(params)
    }
}
END {
    bad = 0; n = 0
    for (f in decl) {
        ++n
        if (!(f in def)) { print "FAIL: " f " is declared, never defined"; ++bad }
        else if (decl[f] != def[f]) { print "FAIL: " f ": declared (" decl[f] " ), defined (" def[f] " )"; ++bad }
    }
    printf "test_header_names: %d passed, %d failed\n", n - bad, bad
    exit bad != 0
}' "$h"
