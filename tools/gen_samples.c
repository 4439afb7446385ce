/* gen_samples.c - prints ambshadow.h's sample sets (ambs__sample_sets).

   Each set of N points is a golden-angle (Vogel) spiral: point j at radius
   sqrt((j + 0.5) / N) and angle j * pi * (3 - sqrt 5). Every point stands
   for an equal share of the unit disc's area, so the set is stratified in
   radius and angle at once: a far better integrator of the disc than the
   seed's 16 Poisson points (docs/bench.md measures it). Points 4i + k of
   a 4N-point set are themselves a spiral-like N-point set, which is what
   interleaved sampling uses as subset k.

   Build and run:  cc -std=c99 -O2 tools/gen_samples.c -o gen -lm && ./gen
   tests/test_samples.sh checks that the header holds exactly this output. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#define SETS(X) X(4) X(8) X(12) X(16) X(24) X(32) X(64)

/* %.9g of a float, always with a decimal point (a valid C float literal) */
static void print_float(double v)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%.9g", (double)(float)v);
    printf("%s%sf", buf, strchr(buf, '.') || strchr(buf, 'e') ? "" : ".0");
}

static void print_set(int n)
{
    const double pi = 3.14159265358979323846, golden = pi * (3.0 - sqrt(5.0));
    int j;
    printf("static const float ambs__set%d[2 * %d] = {\n", n, n);
    for (j = 0; j < n; ++j) {
        double r = sqrt((j + 0.5) / n), a = j * golden;
        printf("%s", j % 4 == 0 ? "    " : " ");
        print_float(r * cos(a));
        printf(", ");
        print_float(r * sin(a));
        printf(",%s", j % 4 == 3 || j == n - 1 ? "\n" : "");
    }
    printf("};\n");
}

int main(void)
{
#define PRINT(n) print_set(n);
    SETS(PRINT)
    return 0;
}
