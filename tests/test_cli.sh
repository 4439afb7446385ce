#!/bin/sh
# test_cli.sh - ambshadow_cli against good and bad files and flags.
# A bad case passes when the CLI exits 1 or 2 (not a crash), prints exactly
# one line on stderr and writes no output file. The cases about file
# permissions run as the user nobody when this runs as root (runuser or
# setpriv, from util-linux), since root writes where nobody else may.
# usage: [CLI_WRAP="valgrind ..."] tests/test_cli.sh path/to/ambshadow_cli [suite-name]
cli_bin=${1:-build/ambshadow_cli}
suite=${2:-test_cli}
dir=$(mktemp -d)
trap 'chmod -R u+w "$dir" 2>/dev/null; rm -rf "$dir"' EXIT
cli() { $CLI_WRAP "$cli_bin" "$@"; }
pass=0
fail=0

ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*" >&2; }

# expect_error NAME ARGS...: a clean one-line failure, nothing written
expect_error() {
    name=$1
    shift
    rm -f "$dir/out.pgm"
    cli "$@" >"$dir/stdout" 2>"$dir/stderr"
    rc=$?
    lines=$(wc -l <"$dir/stderr")
    if [ "$rc" -ne 1 ] && [ "$rc" -ne 2 ]; then bad "$name: exit $rc"; return; fi
    if [ "$lines" -ne 1 ]; then bad "$name: $lines lines on stderr"; cat "$dir/stderr" >&2; return; fi
    if [ -e "$dir/out.pgm" ]; then bad "$name: wrote an output"; return; fi
    ok
}

# Files. A 2x1 depth map: 100 then 110.
printf 'P5\n2 1\n255\n\144\156' >"$dir/d.pgm"
printf 'P5\n# a comment\n2 1\n255\n\144\156' >"$dir/comment.pgm"
printf 'P6\n2 1\n255\n\310\310\310\310\310\310' >"$dir/c.ppm"
printf 'P7\nWIDTH 2\nHEIGHT 1\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n\310\310\310\101\310\310\310\377' >"$dir/c.pam"
printf 'P6\n3 1\n255\n\310\310\310\310\310\310\310\310\310' >"$dir/wide.ppm"
printf 'P2\n2 1\n255\n100 110\n' >"$dir/ascii.pgm"
printf 'GIF89a' >"$dir/gif.pgm"
: >"$dir/empty.pgm"
printf 'P5\n2 1\n255\n\144' >"$dir/short.pgm"
printf 'P5\n2 1\n' >"$dir/nohead.pgm"
printf 'P5\n99999 99999\n255\n' >"$dir/huge.pgm"
printf 'P5\n9999999999 1\n255\n' >"$dir/overflow.pgm"
printf 'P5\n0 1\n255\n' >"$dir/zero.pgm"
printf 'P5\n-2 1\n255\n' >"$dir/negative.pgm"
printf 'P5\n2 1\n65535\n\000\144\000\156' >"$dir/deep.pgm"
printf 'P5\n2 1\n1\n\000\001' >"$dir/maxval1.pgm"
printf 'P7\nWIDTH 2\nHEIGHT 1\nDEPTH 2\nMAXVAL 255\n' >"$dir/noend.pam"
printf 'P7\nWIDTH 2\nHEIGHT 1\nDEPTH 2\nMAXVAL 255\nENDHDR\n\001\002\003\004' >"$dir/depth2.pam"
printf 'P7\nWIDTH 2\nHEIGHT 1\nBOGUS 1\nENDHDR\n' >"$dir/bogus.pam"

loud="--samples 4 --spread 0 --offset 1,0 --blur 0"
one="--quiet $loud"

# Good runs: the raw map of a hand-computed case (x=0 sees L=10 with all 4
# taps, each weighing 4 seed samples: 255 - 16 * 10.4 = 88.6 -> 89).
if cli $one --raw "$dir/raw.pgm" "$dir/d.pgm" && printf 'P5\n2 1\n255\n\131\377' | cmp -s - "$dir/raw.pgm"; then ok; else bad "raw map of the hand case"; fi
if cli $one --raw "$dir/raw2.pgm" "$dir/comment.pgm" && cmp -s "$dir/raw.pgm" "$dir/raw2.pgm"; then ok; else bad "PGM with a comment"; fi
if cli $one --float --raw "$dir/rawf.pgm" "$dir/d.pgm" && cmp -s "$dir/raw.pgm" "$dir/rawf.pgm"; then ok; else bad "--float on the hand case"; fi
# Composite: 200 * 89 / 255 = 69.8 -> 70, alpha kept from the PAM.
if cli $one --out "$dir/o.ppm" "$dir/d.pgm" "$dir/c.ppm" && printf 'P6\n2 1\n255\n\106\106\106\310\310\310' | cmp -s - "$dir/o.ppm"; then ok; else bad "PPM composite"; fi
if cli $one --out "$dir/o.png" --ambient "$dir/a.png" "$dir/d.pgm" "$dir/c.pam" && [ "$(head -c 4 "$dir/o.png" | od -An -c | tr -d ' ')" = "211PNG" ]; then ok; else bad "PNG outputs"; fi
if cli --quiet --seed-shader --depth-aware --blur 1.5 --ambient "$dir/a.pgm" "$dir/d.pgm" && [ -s "$dir/a.pgm" ]; then ok; else bad "seed shader + depth-aware"; fi
if cli --help | grep -q -- '--seed-shader'; then ok; else bad "--help"; fi
# Quality levels and variants run; --report measures against the converged reference.
for q in seed low medium high ultra; do
    if cli --quiet --quality $q --ambient "$dir/q.pgm" "$dir/d.pgm" && [ -s "$dir/q.pgm" ]; then ok; else bad "--quality $q"; fi
done
# A near layer (8) below a far one (0): the plain blur darkens the near side's edge, the
# depth-aware one (low..ultra) does not; --depth-aware and --no-depth-aware win over the
# level wherever they stand.
{ printf 'P5\n40 20\n255\n'; head -c 400 /dev/zero; head -c 400 /dev/zero | tr '\0' '\010'; } >"$dir/edge.pgm"
if cli --quiet --quality seed --depth-aware --ambient "$dir/e1.pgm" "$dir/edge.pgm" &&
   cli --quiet --depth-aware --ambient "$dir/e2.pgm" "$dir/edge.pgm" && cmp -s "$dir/e1.pgm" "$dir/e2.pgm"; then ok
else bad "--quality seed --depth-aware is depth-aware"; fi
if cli --quiet --quality medium --ambient "$dir/e3.pgm" "$dir/edge.pgm" &&
   cli --quiet --quality medium --no-depth-aware --ambient "$dir/e4.pgm" "$dir/edge.pgm" &&
   cli --quiet --no-depth-aware --quality medium --ambient "$dir/e5.pgm" "$dir/edge.pgm" &&
   ! cmp -s "$dir/e3.pgm" "$dir/e4.pgm" && cmp -s "$dir/e4.pgm" "$dir/e5.pgm"; then ok
else bad "--quality medium is depth-aware, --no-depth-aware turns it off"; fi
if cli --quiet --half-res --samples 12 --blur-approx box --ambient "$dir/h.pgm" "$dir/d.pgm" && [ -s "$dir/h.pgm" ]; then ok; else bad "--half-res"; fi
if cli --quiet --interleave --samples 32 --blur-approx none --ambient "$dir/i.pgm" "$dir/d.pgm" && [ -s "$dir/i.pgm" ]; then ok; else bad "--interleave"; fi
# --samples over an interleaved level: a quarter of the set a pixel (MEDIUM is 4 of the 16-point spiral, so
# --samples 16 gives its bytes; --samples 4 and 64, 1 and 16 a pixel, run)
if cli --quiet --quality medium --ambient "$dir/m1.pgm" "$dir/edge.pgm" &&
   cli --quiet --quality medium --samples 16 --ambient "$dir/m2.pgm" "$dir/edge.pgm" && cmp -s "$dir/m1.pgm" "$dir/m2.pgm" &&
   cli --quiet --quality medium --samples 4 --ambient "$dir/m3.pgm" "$dir/edge.pgm" &&
   cli --quiet --samples 64 --quality ultra --ambient "$dir/m4.pgm" "$dir/edge.pgm"; then ok
else bad "--samples over an interleaved level"; fi
# the hand case's converged reference: 255 - 16 (5222 - 2560) / 256 = 88.625; 89 is 0.375 off
if cli $one --report --raw "$dir/r.pgm" "$dir/d.pgm" | grep -q 'raw      max 0.4, mean 0.188'; then ok; else bad "--report"; fi
# A depth-aware level's report measures against the depth-aware reference: a
# square 10 levels nearer than its ground casts, and its own edge, unshaded
# by a halo-free level, is no error (against the plain Gaussian's halo,
# HIGH's blurred map measured 39 levels off there; here 4).
awk 'BEGIN { printf "P5\n48 48\n255\n"; for (y = 0; y < 48; ++y) for (x = 0; x < 48; ++x)
             printf "%c", (x >= 16 && x < 32 && y >= 16 && y < 32) ? 110 : 100 }' >"$dir/square.pgm"
worst=$(cli --quality high --report --raw "$dir/r.pgm" "$dir/square.pgm" | sed -n 's/^report:   blurred  max \([0-9.]*\),.*/\1/p')
if [ -n "$worst" ] && awk "BEGIN { exit !($worst < 10) }"; then ok; else bad "--report of a depth-aware level: blurred max '$worst'"; fi
# LOW's box blur is measured against the same Gaussian as MEDIUM: the same
# pixels shaded in either map (the reference's; a box-blurred one reaches
# fewer: 718 of them here, against 1115)
shaded_of() { cli --quality "$1" --report --raw "$dir/r.pgm" "$dir/square.pgm" | sed -n 's/^report:   blurred .* the \([0-9]*\) shaded.*/\1/p'; }
low=$(shaded_of low)
medium=$(shaded_of medium)
if [ -n "$low" ] && [ "$low" = "$medium" ]; then ok; else bad "--report of LOW: '$low' shaded pixels, MEDIUM '$medium'"; fi

o="--raw $dir/out.pgm"
# Bad files.
expect_error "missing file" $o "$dir/none.pgm"
expect_error "empty file" $o "$dir/empty.pgm"
expect_error "wrong magic" $o "$dir/gif.pgm"
expect_error "ascii PGM" $o "$dir/ascii.pgm"
expect_error "truncated data" $o "$dir/short.pgm"
expect_error "truncated header" $o "$dir/nohead.pgm"
expect_error "absurd size" $o "$dir/huge.pgm"
expect_error "overflowing size" $o "$dir/overflow.pgm"
expect_error "zero size" $o "$dir/zero.pgm"
expect_error "negative size" $o "$dir/negative.pgm"
expect_error "maxval 65535" $o "$dir/deep.pgm"
expect_error "maxval 1" $o "$dir/maxval1.pgm"
expect_error "PAM without ENDHDR" $o "$dir/noend.pam"
expect_error "PAM depth 2" $o "$dir/depth2.pam"
expect_error "PAM unknown field" $o "$dir/bogus.pam"
expect_error "colour as depth" $o "$dir/c.ppm"
expect_error "colour of another size" --out "$dir/out.pgm" "$dir/d.pgm" "$dir/wide.ppm"
expect_error "grey colour image" --out "$dir/out.pgm" "$dir/d.pgm" "$dir/d.pgm"
expect_error "truncated colour" --out "$dir/out.pgm" "$dir/d.pgm" "$dir/short.pgm"
# Bad flags.
expect_error "unknown flag" --bogus $o "$dir/d.pgm"
expect_error "no input" $o
expect_error "no output" "$dir/d.pgm"
expect_error "out without colour" --out "$dir/out.pgm" "$dir/d.pgm"
expect_error "three inputs" $o "$dir/d.pgm" "$dir/c.ppm" "$dir/c.ppm"
expect_error "missing value" "$dir/d.pgm" --raw
expect_error "samples 0" --samples 0 $o "$dir/d.pgm"
expect_error "samples 17" --samples 17 $o "$dir/d.pgm"
expect_error "samples 5" --samples 5 $o "$dir/d.pgm"
expect_error "quality bogus" --quality bogus $o "$dir/d.pgm"
expect_error "blur-approx bogus" --blur-approx fast $o "$dir/d.pgm"
expect_error "float half-res" --float --half-res $o "$dir/d.pgm"
expect_error "samples text" --samples many $o "$dir/d.pgm"
expect_error "threshold nan" --threshold nan $o "$dir/d.pgm"
expect_error "threshold inf" --threshold inf $o "$dir/d.pgm"
expect_error "threshold junk" --threshold 0.01x $o "$dir/d.pgm"
expect_error "threshold negative" --threshold -0.1 $o "$dir/d.pgm"
expect_error "cutoff above 1" --cutoff 2 $o "$dir/d.pgm"
expect_error "cutoff below threshold" --threshold 0.2 --cutoff 0.1 $o "$dir/d.pgm"
expect_error "spread negative" --spread -1 $o "$dir/d.pgm"
expect_error "spread triple" --spread 1,2,3 $o "$dir/d.pgm"
expect_error "spread huge" --spread 1e9 $o "$dir/d.pgm"
expect_error "offset single" --offset 1 $o "$dir/d.pgm"
expect_error "blur negative" --blur -1 $o "$dir/d.pgm"
expect_error "blur huge" --blur 1000 $o "$dir/d.pgm"
expect_error "tolerance" --tolerance 3 $o "$dir/d.pgm"
expect_error "strength" --strength 2 --out "$dir/out.pgm" "$dir/d.pgm" "$dir/c.ppm"
expect_error "tint pair" --tint 1,2 $o "$dir/d.pgm"
expect_error "tint range" --tint 1,2,300 $o "$dir/d.pgm"
expect_error "unwritable output" --raw "$dir/no/such/dir/x.pgm" "$dir/d.pgm"
expect_error "layer spacing 256" --layer-spacing 256 $o "$dir/d.pgm"
expect_error "strength 0" --strength 0 --out "$dir/out.ppm" "$dir/d.pgm" "$dir/c.ppm"
expect_error "output over the input" --raw "$dir/d.pgm" "$dir/d.pgm"
expect_error "two outputs, one file" --raw "$dir/out.pgm" --ambient "$dir/out.pgm" "$dir/d.pgm"
expect_error "jpeg output" --out "$dir/o.jpg" "$dir/d.pgm" "$dir/c.ppm"
expect_error "grey output as ppm" --raw "$dir/o.ppm" "$dir/d.pgm"

# Messages name the value and what is allowed, in the CLI's terms (no
# internal names), and the file and reason for I/O.
# says NAME PATTERN ARGS...: the one stderr line matches PATTERN (grep -E)
says() {
    name=$1
    pattern=$2
    shift 2
    cli "$@" >"$dir/stdout" 2>"$dir/stderr"
    if grep -qE -- "$pattern" "$dir/stderr" && ! grep -q 'AMBS_' "$dir/stderr"; then ok; else bad "$name: '$(cat "$dir/stderr")' does not match '$pattern'"; fi
}
says "cutoff names both values" '--cutoff 0.1: .*threshold \(0.2\)' --threshold 0.2 --cutoff 0.1 $o "$dir/d.pgm"
says "threshold alone names itself and the default cutoff" '^ambshadow_cli: --threshold 0.1: must be below the cutoff \(0.08;' --threshold 0.1 $o "$dir/d.pgm"
says "a default shown in its fewest digits" '--cutoff 2: must be above the threshold \(0.01\)' --cutoff 2 $o "$dir/d.pgm"
says "blur names the value and range" '--blur 100: must be 0..21.33 pixels' --blur 100 $o "$dir/d.pgm"
says "unwritable names the file and why" "cannot write $dir/no/such/dir/x.pgm: No such file" --raw "$dir/no/such/dir/x.pgm" "$dir/d.pgm"
says "16-bit input says how to convert" 'maxval 65535.*pamdepth 255' $o "$dir/deep.pgm"
says "overwrite refused by name" "--raw $dir/d.pgm: is an input file" --raw "$dir/d.pgm" "$dir/d.pgm"
says "jpeg refused by name" "--out $dir/o.jpg: writes .png or .ppm" --out "$dir/o.jpg" "$dir/d.pgm" "$dir/c.ppm"
says "colour size named" '3x1 with 3 channel.*2x1' --out "$dir/out.ppm" "$dir/d.pgm" "$dir/wide.ppm"
if [ "$(cat "$dir/d.pgm" | od -An -tu1 | tr -s ' ')" = " 80 53 10 50 32 49 10 50 53 53 10 100 110" ]; then ok; else bad "the input survived"; fi

# -h, the summary line and --quiet.
if cli -h | grep -q -- '--layer-spacing'; then ok; else bad "-h"; fi
if cli $loud --raw "$dir/r.pgm" "$dir/d.pgm" >"$dir/stdout" && [ "$(wc -l <"$dir/stdout")" -eq 1 ] &&
   grep -qE '2x1: ambient [0-9.]+ ms, blur [0-9.]+ ms, composite [0-9.]+ ms; 50.0% of pixels shaded; wrote .*r.pgm' "$dir/stdout"; then ok; else bad "summary line: $(cat "$dir/stdout")"; fi
if cli --quiet $one --raw "$dir/r.pgm" "$dir/d.pgm" >"$dir/stdout" && [ ! -s "$dir/stdout" ]; then ok; else bad "--quiet"; fi

# Layer spacing, a hand case: depth 0 then 64 at spacing 64 is the seed's
# 4-level gap; 16 samples' worth of it: 65280 - 16 (5222 - 1024) < 0 -> 0.
printf 'P5\n2 1\n255\n\000\100' >"$dir/d64.pgm"
if cli $one --layer-spacing 64 --raw "$dir/r64.pgm" "$dir/d64.pgm" >/dev/null && printf 'P5\n2 1\n255\n\000\377' | cmp -s - "$dir/r64.pgm"; then ok; else bad "--layer-spacing 64 hand case"; fi
if cli $one --raw "$dir/r64s.pgm" "$dir/d64.pgm" >/dev/null && printf 'P5\n2 1\n255\n\377\377' | cmp -s - "$dir/r64s.pgm"; then ok; else bad "a 64-level gap casts nothing at the seed's spacing"; fi

# --layer-spacing 0 is the library's 0: the seed's 4.
if cli $one --layer-spacing 0 --raw "$dir/r0.pgm" "$dir/d.pgm" && cmp -s "$dir/raw.pgm" "$dir/r0.pgm"; then ok; else bad "--layer-spacing 0 is 4"; fi
# A comment right after maxval ends at the newline that ends the header.
printf 'P5\n2 1\n255#c\n\144\156' >"$dir/maxcomment.pgm"
if cli $one --raw "$dir/rc.pgm" "$dir/maxcomment.pgm" && cmp -s "$dir/raw.pgm" "$dir/rc.pgm"; then ok; else bad "255#comment"; fi
# A number that underflows to 0 is a number: sigma 1e-320 is no blur.
if cli --quiet --samples 4 --spread 0 --offset 1,0 --blur 1e-320 --raw "$dir/ru.pgm" "$dir/d.pgm" && cmp -s "$dir/raw.pgm" "$dir/ru.pgm"; then ok; else bad "--blur 1e-320"; fi

# The real reason first: inputs and parameters are checked before "nothing to write".
says "missing input before no output" "none.pgm: cannot open: No such file or directory" "$dir/none.pgm"
says "directory as input" "cannot read: Is a directory" --raw "$dir/out.pgm" "$dir"
says "strength before no output" '--strength 0: must be in \(0, 1\]' --strength 0 "$dir/d.pgm"
says "blur before no output" '--blur 30: must be 0..21.33' --blur 30 "$dir/d.pgm"
says "stdin refused by name" 'standard input is not supported' --raw "$dir/out.pgm" -
says "stdout refused by name" '--raw -: writing to standard output is not supported' --raw - "$dir/d.pgm"
says "report's spread limit" 'converged reference takes spreads up to 256 pixels' --report --spread 300 --raw "$dir/out.pgm" "$dir/d.pgm"
expect_error "report's spread limit writes nothing" --report --spread 300 --raw "$dir/out.pgm" "$dir/d.pgm"
printf 'P7\nWIDTH 2\nHEIGHT 1\nDEPTH 1\nENDHDR\n\144\156' >"$dir/nomax.pam"
printf 'P7\nWIDTH 20x\nHEIGHT 1\nDEPTH 1\nMAXVAL 255\nENDHDR\n\144\156' >"$dir/w20x.pam"
printf 'P7\nWIDTH 2\nHEIGHT 1\nDEPTH 3\nMAXVAL 255\nTUPLTYPE GRAYSCALE\nENDHDR\n\144\156\144\156\144\156' >"$dir/tuple.pam"
printf 'P7\nWIDTH 2\nHEIGHT 1\nDEPTH 1\nMAXVAL 255\nTUPLTYPE GRAYSCALE\nENDHDR\n\144\156' >"$dir/grey.pam"
says "PAM without MAXVAL" 'PAM header has no MAXVAL' $o "$dir/nomax.pam"
says "PAM WIDTH 20x" "PAM WIDTH '20x' is not a whole number" $o "$dir/w20x.pam"
says "PAM TUPLTYPE against DEPTH" 'TUPLTYPE GRAYSCALE needs DEPTH 1, the header says 3' $o "$dir/tuple.pam"
if cli $one --raw "$dir/rp.pgm" "$dir/grey.pam" && cmp -s "$dir/raw.pgm" "$dir/rp.pgm"; then ok; else bad "a GRAYSCALE PAM as depth"; fi

# Outputs are all or none, and never remove what the run did not create.
mkdir -p "$dir/o"
# no_temp: no new file of a run is left in o/
no_temp() { if ls -a "$dir/o" | grep -q 'ambs-'; then bad "$1: a new file left behind: $(ls -a "$dir/o")"; else ok; fi; }
expect_error "second output unwritable" --raw "$dir/o/r.pgm" --ambient "$dir/nodir/a.pgm" "$dir/d.pgm"
if [ -e "$dir/o/r.pgm" ]; then bad "a failed run left its first output"; else ok; fi
no_temp "second output unwritable"
printf 'old' >"$dir/o/keep.pgm"
expect_error "failed run keeps an old file" --raw "$dir/o/keep.pgm" --ambient "$dir/nodir/a.pgm" "$dir/d.pgm"
if [ "$(cat "$dir/o/keep.pgm")" = old ]; then ok; else bad "a failed run changed a file it did not create"; fi
mkdir "$dir/o/sub.pgm"
says "directory as output" "cannot write $dir/o/sub.pgm: Is a directory" --raw "$dir/o/sub.pgm" "$dir/d.pgm"
if [ -d "$dir/o/sub.pgm" ]; then ok; else bad "the directory named as output is gone"; fi
says "two outputs, one file by two names" "--ambient $dir/./o/x.pgm: names the same file as --raw $dir/o/x.pgm" --raw "$dir/o/x.pgm" --ambient "$dir/./o/x.pgm" "$dir/d.pgm"
if [ -e "$dir/o/x.pgm" ]; then bad "two names of one file: written"; else ok; fi
printf 'old' >"$dir/o/y.pgm"
ln -s y.pgm "$dir/o/link.pgm"
says "an existing file by a link" "--ambient $dir/o/link.pgm: names the same file as --raw" --raw "$dir/o/y.pgm" --ambient "$dir/o/link.pgm" "$dir/d.pgm"
ln -s ../d.pgm "$dir/o/input.pgm"
says "the input by a link" "--raw $dir/o/input.pgm: is an input file" --raw "$dir/o/input.pgm" "$dir/d.pgm"
# a successful run replaces an old file whole, keeping its mode
printf 'a much longer old content than the new map' >"$dir/o/replace.pgm"
chmod 640 "$dir/o/replace.pgm"
if cli $one --raw "$dir/o/replace.pgm" "$dir/d.pgm" && cmp -s "$dir/raw.pgm" "$dir/o/replace.pgm" &&
   [ "$(stat -c %a "$dir/o/replace.pgm")" = 640 ]; then ok; else bad "replacing an old output"; fi
no_temp "successful runs"

# Links and special files: a link's file is replaced and the link stays a
# link; a link to nothing and a FIFO are refused; a long name works (the new
# file beside it has a short name of its own).
printf 'old' >"$dir/o/real.pgm"
ln -s real.pgm "$dir/o/via.pgm"
if cli $one --raw "$dir/o/via.pgm" "$dir/d.pgm" && [ -L "$dir/o/via.pgm" ] && cmp -s "$dir/raw.pgm" "$dir/o/real.pgm"; then ok
else bad "an output through a symbolic link"; fi
ln -s nothing.pgm "$dir/o/dangling.pgm"
says "a link to nothing" "cannot write $dir/o/dangling.pgm: a symbolic link to nothing" --raw "$dir/o/dangling.pgm" "$dir/d.pgm"
if [ -L "$dir/o/dangling.pgm" ] && [ ! -e "$dir/o/nothing.pgm" ]; then ok; else bad "the dangling link changed"; fi
mkfifo "$dir/o/fifo.pgm"
says "a FIFO as output" "cannot write $dir/o/fifo.pgm: not a regular file" --raw "$dir/o/fifo.pgm" "$dir/d.pgm"
if [ -p "$dir/o/fifo.pgm" ]; then ok; else bad "the FIFO was replaced"; fi
long="$dir/o/$(printf '%0245d' 0).pgm"
if cli $one --raw "$long" "$dir/d.pgm" && cmp -s "$dir/raw.pgm" "$long"; then ok; else bad "a 249-character file name"; fi
# A path of PATH_MAX characters or more (4096 with its end: more than the
# system takes) is refused, not cut short: cut to its first 4095 a path
# names another file, which the run would replace. A path of 4095 is
# written (names long enough that the new file beside each, named after
# the path's directory, fits too). path_of N NAME: a path of N characters
# in $dir/o ending in NAME.
path_of() {
    pad=$(($1 - ${#dir} - 3 - ${#2})) # "/o/", the name
    odd=$(if [ $((pad % 2)) -eq 1 ]; then printf /; fi)
    printf '%s' "$dir/o/$odd$(printf "%$((pad / 2))s" "" | sed 's| |./|g')$2"
}
precious="precious$(printf '%032d' 0).pg"
printf 'precious' >"$dir/o/$precious"
for tail in m m.new.pgm; do # 4096 and 4104 characters, the first 4095 $precious
    p=$(path_of 4095 "$precious")$tail
    says "a path of ${#p} characters" "^ambshadow_cli: --raw: a path of ${#p} characters: at most 4095\$" --raw "$p" "$dir/d.pgm"
    expect_error "a path of ${#p} characters: one line" --raw "$p" "$dir/d.pgm"
done
if [ "$(cat "$dir/o/$precious")" = precious ]; then ok; else bad "a path cut short replaced another file"; fi
p=$(path_of 4095 "fits$(printf '%032d' 0).pgm")
if cli $one --raw "$p" "$dir/d.pgm" && cmp -s "$dir/raw.pgm" "$p"; then ok; else bad "a path of 4095 characters"; fi
no_temp "links, FIFOs and long names"
# A run killed while writing (here by its file-size limit) removes its new files.
{ printf 'P5\n64 64\n255\n'; head -c 4096 /dev/zero; } >"$dir/big.pgm"
( ulimit -f 1; cli $one --raw "$dir/o/big.pgm" "$dir/big.pgm" ) >/dev/null 2>&1
if [ ! -e "$dir/o/big.pgm" ]; then ok; else bad "a killed run left its output"; fi
no_temp "a killed run"
# One line, the value as given.
says "a newline in a value stays one line" '--quality x\?y: needs seed' --quality "$(printf 'x\ny')" $o "$dir/d.pgm"
expect_error "a newline in a value: one line" --quality "$(printf 'x\ny')" $o "$dir/d.pgm"
says "strength as given" '--strength 1.0000001: must be in \(0, 1\]' --strength 1.0000001 --out "$dir/out.ppm" "$dir/d.pgm" "$dir/c.ppm"
# PAM and PNM headers read strictly.
printf 'P7\nWIDTH 2%070dx\nHEIGHT 1\nDEPTH 1\nMAXVAL 255\nENDHDR\n\144\156' 0 | tr 0 ' ' >"$dir/padded.pam"
says "a PAM line too long is not cut short" 'PAM header line too long' $o "$dir/padded.pam"
printf 'P7\nWIDTH 2\nWIDTH 2\nHEIGHT 1\nDEPTH 1\nMAXVAL 255\nENDHDR\n\144\156' >"$dir/twice.pam"
says "a PAM field twice" 'PAM WIDTH given twice' $o "$dir/twice.pam"
printf 'P7\nWIDTH 2\nHEIGHT 1\nDEPTH 1\nMAXVAL 255\nENDHDR junk\n\144\156' >"$dir/endjunk.pam"
says "ENDHDR with more" 'PAM ENDHDR with more on its line' $o "$dir/endjunk.pam"
printf 'P52 1 255\n\144\156' >"$dir/nospace.pgm"
says "no space after the magic" 'no space after the magic number' $o "$dir/nospace.pgm"

# Permissions, as a user root's rights do not hide: a read-only file, a
# read-only directory. Run as nobody when root.
as_user=""
if [ "$(id -u)" = 0 ]; then
    if command -v runuser >/dev/null 2>&1; then as_user="runuser -u nobody --"
    elif command -v setpriv >/dev/null 2>&1; then as_user="setpriv --reuid=nobody --regid=nogroup --clear-groups"
    else bad "running as root without runuser or setpriv (util-linux): the permission cases cannot run"; fi
fi
if [ "$(id -u)" != 0 ] || [ -n "$as_user" ]; then
    chmod 755 "$dir"
    mkdir -p "$dir/u" "$dir/u/bin" "$dir/u/ro"
    cp "$cli_bin" "$dir/u/bin/ambshadow_cli"
    chmod 755 "$dir/u/bin" "$dir/u/bin/ambshadow_cli"
    printf 'keep me' >"$dir/u/readonly.pgm"
    [ "$(id -u)" = 0 ] && chown -R nobody "$dir/u"
    chmod 444 "$dir/u/readonly.pgm"
    chmod 555 "$dir/u/ro"
    ucli() { $as_user $CLI_WRAP "$dir/u/bin/ambshadow_cli" "$@"; }
    ucli $one --raw "$dir/u/readonly.pgm" "$dir/d.pgm" >"$dir/stdout" 2>"$dir/stderr"
    if [ $? -eq 1 ] && grep -q "cannot write $dir/u/readonly.pgm: Permission denied" "$dir/stderr" &&
       [ "$(cat "$dir/u/readonly.pgm")" = "keep me" ]; then ok; else bad "read-only output: $(cat "$dir/stderr")"; fi
    ucli $one --raw "$dir/u/ro/x.pgm" "$dir/d.pgm" >"$dir/stdout" 2>"$dir/stderr"
    if [ $? -eq 1 ] && grep -q "cannot write $dir/u/ro/x.pgm: Permission denied" "$dir/stderr" &&
       [ -z "$(ls -A "$dir/u/ro")" ]; then ok; else bad "read-only directory: $(cat "$dir/stderr")"; fi
    ucli $one --raw "$dir/u/fine.pgm" "$dir/d.pgm" && cmp -s "$dir/raw.pgm" "$dir/u/fine.pgm" && ok || bad "as nobody, a writable place"
    ucli $one --raw "$dir/u/fine2.pgm" --ambient "$dir/u/readonly.pgm" "$dir/d.pgm" 2>/dev/null
    if [ ! -e "$dir/u/fine2.pgm" ] && [ "$(cat "$dir/u/readonly.pgm")" = "keep me" ]; then ok; else bad "read-only second output: the first was written"; fi
    if [ "$(id -u)" = 0 ]; then # a sticky directory: another user's writable file cannot be renamed over
        mkdir -m 1777 "$dir/u/sticky"
        printf 'roots' >"$dir/u/sticky/b.pgm"
        chmod 666 "$dir/u/sticky/b.pgm"
        $as_user sh -c "printf old >'$dir/u/sticky/a.pgm'"
        ucli $one --raw "$dir/u/sticky/a.pgm" --ambient "$dir/u/sticky/b.pgm" "$dir/d.pgm" >"$dir/stdout" 2>"$dir/stderr"
        if [ $? -eq 1 ] && grep -q "sticky directory" "$dir/stderr" && [ "$(cat "$dir/u/sticky/a.pgm")" = old ] &&
           [ "$(cat "$dir/u/sticky/b.pgm")" = roots ] && ! ls -a "$dir/u/sticky" | grep -q ambs-; then ok
        else bad "a sticky directory: $(cat "$dir/stderr")"; fi
    fi
fi

# --layers: a game's own layer depths give the bytes of the same layers 4
# levels apart with the seed's values (depths 0, 30, 100, 180 as 0, 4, 8, 12).
printf 'P5\n4 1\n255\n\000\036\144\264' >"$dir/uneven.pgm"
printf 'P5\n4 1\n255\n\000\004\010\014' >"$dir/seedlayers.pgm"
if cli $one --layers 0,30,100,180 --raw "$dir/ul.pgm" "$dir/uneven.pgm" && cli $one --raw "$dir/sl.pgm" "$dir/seedlayers.pgm" &&
   cmp -s "$dir/ul.pgm" "$dir/sl.pgm" && cli $one --raw "$dir/ul0.pgm" "$dir/uneven.pgm" >/dev/null &&
   ! cmp -s "$dir/ul.pgm" "$dir/ul0.pgm"; then ok; else bad "--layers is the seed's look (and shades what the default does not)"; fi
expect_error "layers not increasing" --layers 0,30,20 $o "$dir/d.pgm"
cli --layers 0,30,20 $o "$dir/d.pgm" 2>/dev/null
if [ $? -eq 2 ]; then ok; else bad "a bad table is a command-line error (exit 2)"; fi
says "layers not increasing named" '--layers: 20 after 30: the levels must increase' --layers 0,30,20 $o "$dir/d.pgm"
expect_error "layers and a spacing" --layers 0,30 --layer-spacing 8 $o "$dir/d.pgm"
expect_error "layers out of range" --layers 0,300 $o "$dir/d.pgm"
says "layers and a spacing named" '--layer-spacing 8 with --layers: give one' --layers 0,30 --layer-spacing 8 $o "$dir/d.pgm"
# Nothing shaded at the default spacing: the hint names the option that fits.
if cli $loud --raw "$dir/h1.pgm" "$dir/uneven.pgm" | grep -q 'hint: .*unevenly spaced: try --layers 0,30,100,180$'; then ok; else bad "hint for uneven layers"; fi
printf 'P5\n3 1\n255\n\012\074\156' >"$dir/even50.pgm"
if cli $loud --raw "$dir/h2.pgm" "$dir/even50.pgm" | grep -q 'hint: .*3 layers are 50 levels apart: try --layer-spacing 50$'; then ok; else bad "hint for even layers"; fi
if [ -z "$(cli $loud --layer-spacing 4 --raw "$dir/h3.pgm" "$dir/even50.pgm" | grep hint)" ]; then ok; else bad "no hint once a spacing is given"; fi
# layers 4 apart (the seed's spacing) that a cutoff below their step leaves unshaded: no hint (the spacing is not why)
printf 'P5\n2 1\n255\n\150\144' >"$dir/four.pgm"
if cli $loud --cutoff 0.011 --raw "$dir/h4.pgm" "$dir/four.pgm" >"$dir/stdout" && grep -q 'of pixels shaded' "$dir/stdout" &&
   ! grep -q hint "$dir/stdout"; then ok; else bad "no spacing hint for layers 4 apart: $(cat "$dir/stdout")"; fi

echo "$suite: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
