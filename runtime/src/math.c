/* Jason's arithmetic where Java computes more than + - * / do: `**` is
 * Math.pow, `mod` is Java's % and `div` is (int) x / (int) y, all on
 * doubles. Here operands and results are 32-bit; a fractional power is
 * computed in doubles and rounded once. Freestanding: no libm. */
#include "internal.h"
#include "loop_bound.h"

static uint32_t bits_of(float f) {
  uint32_t b;
  __builtin_memcpy(&b, &f, sizeof b);
  return b;
}

static float float_of(uint32_t b) {
  float f;
  __builtin_memcpy(&f, &b, sizeof f);
  return f;
}

static double double_of(uint64_t b) {
  double d;
  __builtin_memcpy(&d, &b, sizeof d);
  return d;
}

static const double kLn2 = 0.69314718055994530942;

/* x = m 2^e for a positive finite x: m in [1, 2), e in *e. */
static float significand(float x, int32_t *e) {
  *e = 0;
  if (bits_of(x) >> 23 == 0) { /* subnormal: scale into the normal range */
    x *= 16777216.0f;
    *e = -24;
  }
  uint32_t b = bits_of(x);
  *e += (int32_t)(b >> 23) - 127;
  return float_of((b & 0x7FFFFFu) | 0x3F800000u);
}

/* ln x for a positive finite x: x = m 2^e with m in [1/sqrt 2, sqrt 2),
 * ln m = 2 atanh s with s = (m - 1) / (m + 1), |s| < 0.172, by its series
 * to s^19 (the rest is below 1e-15 of the result). */
static double log_positive(float x) {
  int32_t e;
  double m = significand(x, &e);
  if (m > 1.41421356237309504880) {
    m *= 0.5;
    e++;
  }
  double s = (m - 1.0) / (m + 1.0), s2 = s * s, sum = 0.0;
  for (int k = 19; k >= 1; k -= 2) {
    ASLC_LOOP_CONSTANT(10);
    sum = sum * s2 + 1.0 / k;
  }
  return 2.0 * s * sum + e * kLn2;
}

/* e^t rounded to a float: t = k ln 2 + r with |r| <= ln 2 / 2, e^r by its
 * Taylor series to r^13 (the rest is below 1e-17), times 2^k. */
static float exp_to_float(double t) {
  if (t > 89.0) return __builtin_inff(); /* beyond the largest float */
  if (t < -104.0) return 0.0f;           /* below half the smallest */
  int32_t k = (int32_t)(t / kLn2 + (t < 0 ? -0.5 : 0.5));
  double r = t - k * kLn2, sum = 1.0;
  for (int n = 13; n >= 1; --n) {
    ASLC_LOOP_CONSTANT(13);
    sum = 1.0 + r * sum / n;
  }
  return (float)(sum * double_of((uint64_t)(k + 1023) << 52));
}

/* x ** n for a whole exponent, by squaring in doubles (rounded once). */
static float whole_power(float x, int32_t n) {
  bool invert = n < 0;
  uint32_t e = invert ? 0u - (uint32_t)n : (uint32_t)n;
  double result = 1.0, square = x;
  while (e) {
    ASLC_LOOP_CONSTANT(32); /* a bit of e each round */
    if (e & 1u) result *= square;
    square *= square;
    e >>= 1;
  }
  return (float)(invert ? 1.0 / result : result);
}

static float fraction_power(float x, float y) {
  if (x == 0.0f || x == -__builtin_inff()) { /* Java: +0 or +inf, by the sign of y and of x */
    return (x == 0.0f) == (y > 0.0f) ? 0.0f : __builtin_inff();
  }
  if (x < 0.0f) return __builtin_nanf(""); /* a negative base has no real fractional power */
  if (x == __builtin_inff()) return y > 0.0f ? __builtin_inff() : 0.0f;
  return exp_to_float(y * log_positive(x));
}

float aslc_rt_power(float x, float y) {
  if (y == 0.0f) return 1.0f; /* Math.pow: even for a NaN base */
  if (x != x || y != y) return __builtin_nanf("");
  if (y >= 2147483648.0f || y <= -2147483648.0f) {
    /* An exponent this large is a whole (even) number: the result is 0, 1
     * or infinity as Math.pow gives (NaN for 1 and an infinite one). */
    float m = x < 0 ? -x : x;
    bool infinite = y == __builtin_inff() || y == -__builtin_inff();
    if (m == 1.0f) return infinite ? __builtin_nanf("") : 1.0f;
    return (m > 1.0f) == (y > 0) ? __builtin_inff() : 0.0f;
  }
  int32_t n = (int32_t)y;
  return (float)n == y ? whole_power(x, n) : fraction_power(x, y);
}

/* x = m 2^e, m a whole number below 2^24. */
static uint32_t split(float x, int32_t *e) {
  uint32_t b = bits_of(x) & 0x7FFFFFFFu;
  if (b >> 23 == 0) {
    *e = -149;
    return b;
  }
  *e = (int32_t)(b >> 23) - 150;
  return (b & 0x7FFFFFu) | 0x800000u;
}

/* Exact, as Java's % is: with |x| = mx 2^ex and |y| = my 2^ey (ex >= ey),
 * the remainder is 2^ey ((mx 2^(ex - ey)) mod my), found one doubling at a
 * time; it keeps x's sign. */
float aslc_rt_float_mod(float x, float y) {
  float ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
  if (x != x || y != y || ax == __builtin_inff() || y == 0.0f) return __builtin_nanf("");
  if (ay == __builtin_inff() || ax < ay) return x;
  int32_t ex, ey;
  uint32_t mx = split(ax, &ex), my = split(ay, &ey);
  uint32_t r = mx % my;
  /* split's exponents lie in -149..104. */
  for (; ex > ey; --ex) {
    ASLC_LOOP_CONSTANT(253);
    r = (r << 1) % my;
  }
  float result = (float)r; /* below 2^24: exact */
  for (; ey > 0; --ey) {
    ASLC_LOOP_CONSTANT(104);
    result *= 2.0f;
  }
  for (; ey < 0; ++ey) {
    ASLC_LOOP_CONSTANT(149);
    result *= 0.5f; /* exact: every step is a multiple of the result */
  }
  return x < 0 ? -result : result;
}

int32_t aslc_rt_float_to_int(float f) {
  if (f != f) return 0;
  if (f >= 2147483648.0f) return INT32_MAX;
  if (f <= -2147483648.0f) return INT32_MIN;
  return (int32_t)f;
}

/* ------------------------------------------------------------- functions
 *
 * Jason's default arithmetic functions (jason.functions), on 32-bit
 * values in single precision: no libm and no double routines. Where Jason
 * reports an error (a wrong argument; a value no 32-bit number is, such as
 * the 4.9E-324 math.max gives for a list with no positive number) it leaves
 * the call unevaluated, which aslc does not compile: the agent stops. */

static bool numeric(const aslc_cell *c) { return c->tag == ASLC_INT || c->tag == ASLC_FLOAT; }

static uint32_t unsupported(const aslc_program *p) {
  aslc_rt_fault(p, ASLC_FAULT_UNSUPPORTED);
  return 0;
}

/* A whole number (or NaN, an infinity, -0.0) as Jason's double of it
 * prints: an int where 32 bits hold it, else the float itself. */
static aslc_cell whole(float x) {
  if (x >= -2147483648.0f && x < 2147483648.0f && !(x == 0.0f && bits_of(x) >> 31)) return aslc_rt_int_cell((int32_t)x);
  return aslc_rt_float_cell(x);
}

/* floor for |x| < 2^23; larger floats are whole already. */
static float floor_small(float x) {
  float i = (float)(int32_t)x; /* toward zero */
  return i > x ? i - 1.0f : i;
}

static bool small(float x) { return x > -8388608.0f && x < 8388608.0f; }

/* Java's Math.round: floor(x + 1/2) exactly, NaN 0; beyond a long it
 * saturates, which no 32-bit value prints as. */
static uint32_t round_to(const aslc_program *p, float x, aslc_cell *out) {
  if (x != x) x = 0.0f;
  if (!(x > -9223372036854775808.0f && x < 9223372036854775808.0f)) return unsupported(p);
  if (small(x)) {
    float f = floor_small(x);
    x = x - f >= 0.5f ? f + 1.0f : f; /* x - f is exact */
  }
  *out = whole(x);
  return 1;
}

/* The square root, correctly rounded: x = m 2^E with E even and m in
 * [2^24, 2^26), then the integer root of m 2^24 (25 bits) digit by digit;
 * its last bit rounds (a root is never exactly halfway). */
static float sqrt_float(float x) {
  if (x != x || x == 0.0f || x == __builtin_inff()) return x;
  if (x < 0.0f) return __builtin_nanf("");
  uint32_t b = bits_of(x), m = b & 0x7FFFFFu;
  int32_t e = (int32_t)(b >> 23);
  if (e == 0) { /* subnormal */
    e = -149;
    while (m < 0x800000u) {
      ASLC_LOOP_CONSTANT(23);
      m <<= 1;
      --e;
    }
  } else {
    m |= 0x800000u;
    e -= 150;
  }
  int32_t shift = (e & 1) ? 1 : 2;
  m <<= shift;
  e -= shift;
  uint64_t rest = (uint64_t)m << 24, root = 0, square = (uint64_t)1 << 48;
  while (square) {
    ASLC_LOOP_CONSTANT(25);
    if (rest >= root + square) {
      rest -= root + square;
      root = (root >> 1) + square;
    } else {
      root >>= 1;
    }
    square >>= 2;
  }
  uint32_t r = (uint32_t)(root >> 1) + (uint32_t)(root & 1u); /* in [2^23, 2^24] */
  /* r 2^(e/2 - 11); a carry into 2^24 moves to the next exponent. */
  return float_of((uint32_t)(e / 2 - 11 + 23 + 127) * 0x800000u + (r - 0x800000u));
}

static const float kLn2High = 0.693115234375f; /* ln 2 to 12 bits: e ln2_high is exact */
static const float kLn2Low = 3.194618329871446e-05f;
static const float kPi = 3.1415927410125732f, kHalfPi = 1.5707963705062866f, kQuarterPi = 0.7853981852531433f;

/* ln x: x = m 2^e with m in [1/sqrt 2, sqrt 2), ln m = 2 atanh s with
 * s = (m - 1) / (m + 1), |s| < 0.172, by its series to s^11. */
static float log_float(float x) {
  if (x != x || x == __builtin_inff()) return x;
  if (x == 0.0f) return -__builtin_inff();
  if (x < 0.0f) return __builtin_nanf("");
  int32_t e;
  float m = significand(x, &e);
  if (m > 1.41421356f) {
    m *= 0.5f;
    e++;
  }
  float s = (m - 1.0f) / (m + 1.0f), s2 = s * s, sum = 0.0f;
  for (int k = 11; k >= 1; k -= 2) {
    ASLC_LOOP_CONSTANT(6);
    sum = sum * s2 + 1.0f / (float)k;
  }
  return (float)e * kLn2High + ((float)e * kLn2Low + 2.0f * s * sum);
}

/* sin r and cos r for |r| <= pi/4 (a little more where rounding put the
 * quadrant off by one), by their Taylor series to r^9 and r^10. */
static float sin_near(float r) {
  float r2 = r * r;
  return r + r * r2 * (-1.0f / 6 + r2 * (1.0f / 120 + r2 * (-1.0f / 5040 + r2 * (1.0f / 362880))));
}

static float cos_near(float r) {
  float r2 = r * r;
  return 1.0f + r2 * (-0.5f + r2 * (1.0f / 24 + r2 * (-1.0f / 720 + r2 * (1.0f / 40320 + r2 * (-1.0f / 3628800)))));
}

/* x = k pi/2 + r, with pi/2 in three parts (11, 11 and 24 bits), so that
 * k c1 and k c2 are exact for |k| < 2^13: |x| < 8192. Larger angles would
 * need more of pi than single precision carries: the caller stops. */
static bool reduce(float x, int32_t *quadrant, float *r) {
  if (!(x > -8192.0f && x < 8192.0f)) return false;
  int32_t k = (int32_t)(x * 0.6366197466850281f + (x < 0.0f ? -0.5f : 0.5f));
  float kf = (float)k;
  *r = ((x - kf * 1.5703125f) - kf * 0.0004837512969970703f) - kf * 7.549790126404332e-08f;
  *quadrant = k & 3;
  return true;
}

/* atan x: 1/x beyond 1, (x - 1) / (x + 1) beyond tan(pi/8), then the
 * series of atan to u^21 (|u| <= 0.4143: the rest is below 1e-10). */
static float atan_float(float x) {
  bool negative = x < 0.0f, inverted, shifted;
  float a = negative ? -x : x;
  if ((inverted = a > 1.0f)) a = 1.0f / a;
  if ((shifted = a > 0.41421357f)) a = (a - 1.0f) / (a + 1.0f);
  float a2 = a * a, sum = 0.0f;
  for (int d = 21; d >= 1; d -= 2) {
    ASLC_LOOP_CONSTANT(11);
    sum = 1.0f / (float)d - a2 * sum;
  }
  /* pi/4 and pi/2 as a float and the rest, which goes in first. */
  float r = a * sum;
  if (shifted) r = kQuarterPi + (r + -2.1855694143368964e-08f);
  if (inverted) r = kHalfPi + (-4.371138828673793e-08f - r);
  return negative ? -r : r;
}

static uint32_t trigonometric(const aslc_program *p, uint32_t id, float x, aslc_cell *out) {
  int32_t q = 0;
  float r = 0.0f, y;
  if (id <= ASLC_FN_TAN) {
    if (x != x || x == __builtin_inff() || x == -__builtin_inff()) {
      *out = aslc_rt_float_cell(__builtin_nanf("")); /* Java: NaN */
      return 1;
    }
    if (!reduce(x, &q, &r)) return unsupported(p);
  }
  switch (id) {
    case ASLC_FN_SIN: y = q & 1 ? cos_near(r) : sin_near(r); y = q & 2 ? -y : y; break;
    case ASLC_FN_COS: y = q & 1 ? sin_near(r) : cos_near(r); y = (q == 1 || q == 2) ? -y : y; break;
    case ASLC_FN_TAN: y = q & 1 ? -cos_near(r) / sin_near(r) : sin_near(r) / cos_near(r); break;
    case ASLC_FN_ATAN: y = atan_float(x); break;
    case ASLC_FN_ASIN: /* atan(x / sqrt(1 - x^2)), the square as (1 - x)(1 + x) */
      y = x >= -1.0f && x <= 1.0f ? atan_float(x / sqrt_float((1.0f - x) * (1.0f + x))) : __builtin_nanf("");
      break;
    default: /* ASLC_FN_ACOS: 2 atan(sqrt((1 - x) / (1 + x))), with no cancellation near 1 */
      y = x >= -1.0f && x <= 1.0f ? 2.0f * atan_float(sqrt_float((1.0f - x) / (1.0f + x))) : __builtin_nanf("");
      break;
  }
  *out = aslc_rt_float_cell(y);
  return 1;
}

/* ------------------------------------------------------------- list arguments */

/* Whether every variable in the `n` cells from `t` is bound (Jason
 * evaluates a function only on ground arguments). */
static bool ground_cells(const aslc_cell *t, uint32_t n, const aslc_cell *vars) {
  for (uint32_t k = 0; k < n; ++k) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS);
    if (t[k].tag == ASLC_ANON || t[k].tag == ASLC_FREE || (t[k].tag == ASLC_VAR && vars[t[k].value].tag == ASLC_FREE)) {
      return false;
    }
  }
  return true;
}

enum { ELEMENT = 1, END = 0, UNBOUND = -1, IMPROPER = -2 };

/* The next element of a list argument: a written list's cells, whose tail
 * may be a variable holding the rest (a ground list). */
static int next_element(const aslc_cell **at, const aslc_cell *vars, const aslc_cell **element) {
  const aslc_cell *c = *at;
  if (c->tag == ASLC_VAR) c = &vars[c->value];
  if (c->tag == ASLC_NIL) return END;
  if (c->tag == ASLC_FREE || c->tag == ASLC_ANON) return UNBOUND;
  if (c->tag != ASLC_CONS) return IMPROPER;
  const aslc_cell *head = c + 1;
  if (!ground_cells(head, head->size, vars)) return UNBOUND;
  *element = head->tag == ASLC_VAR ? &vars[head->value] : head;
  *at = head + head->size;
  return ELEMENT;
}

/* An element as a number: 1; 0 for another term (Jason skips it, or
 * reports it); -1 for an expression, which the frontend keeps out of list
 * arguments but a negated constant (`-3`). */
static int element_number(const aslc_cell *e, aslc_cell *out) {
  if (numeric(e)) {
    *out = *e;
    return 1;
  }
  if (e->tag == ASLC_OP && e->value == ASLC_OP_NEG && e[1].tag == ASLC_INT && e[1].value != 0x80000000u) {
    *out = aslc_rt_int_cell(-(int32_t)e[1].value);
    return 1;
  }
  if (e->tag == ASLC_OP && e->value == ASLC_OP_NEG && e[1].tag == ASLC_FLOAT) {
    *out = aslc_rt_float_cell(-float_of(e[1].value));
    return 1;
  }
  return e->tag == ASLC_OP || e->tag == ASLC_FUNCTION ? -1 : 0;
}

/* a < b as Jason compares numbers (ints exactly). */
static bool less(const aslc_cell *a, const aslc_cell *b) {
  if (a->tag == ASLC_INT && b->tag == ASLC_INT) return (int32_t)a->value < (int32_t)b->value;
  return aslc_rt_as_float(a) < aslc_rt_as_float(b);
}

/* What the list functions need of a list's numbers. */
typedef struct fold {
  uint32_t count;     /* numbers */
  uint32_t others;    /* elements that are no number */
  uint32_t elements;  /* all */
  bool floats;        /* some number is a float: then `sum` is the float sum */
  int64_t int_sum;    /* the ints before the first float, exactly */
  float sum;
  aslc_cell max, min; /* Jason's: the largest above 4.9E-324, the least below 1.8E308 */
  bool has_max, has_min;
} fold;

/* 1 with the fold of the list; 0 if it is not ground (or faulted). */
static uint32_t fold_list(const aslc_program *p, const aslc_cell *list, const aslc_cell *vars, fold *f) {
  __builtin_memset(f, 0, sizeof *f);
  const aslc_cell *at = list, *e = 0;
  for (;;) {
    /* Each element is two cells at least, of the written list or of the
     * variable's value its tail holds. */
    ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS);
    int next = next_element(&at, vars, &e);
    if (next == END) return 1;
    if (next == UNBOUND) return 0;
    if (next == IMPROPER) return unsupported(p);
    f->elements++;
    aslc_cell x;
    int kind = element_number(e, &x);
    if (kind < 0) return unsupported(p);
    if (kind == 0) {
      f->others++;
      continue;
    }
    f->count++;
    if (x.tag == ASLC_FLOAT && !f->floats) {
      f->floats = true;
      f->sum = (float)f->int_sum;
    }
    if (f->floats) f->sum += aslc_rt_as_float(&x);
    else f->int_sum += (int32_t)x.value;
    if (f->has_max ? less(&f->max, &x) : aslc_rt_as_float(&x) > 0.0f) {
      f->max = x;
      f->has_max = true;
    }
    if (f->has_min ? less(&x, &f->min) : aslc_rt_as_float(&x) < __builtin_inff()) {
      f->min = x;
      f->has_min = true;
    }
  }
}

static float sum_of(const fold *f) { return f->floats ? f->sum : (float)f->int_sum; }

/* Math.sqrt(sum (x - mean)^2 / (n - 1)), as Jason computes it (NaN for
 * one number, -0.0 for none). */
static uint32_t std_dev(const aslc_program *p, const aslc_cell *list, const aslc_cell *vars, aslc_cell *out) {
  fold f;
  if (!fold_list(p, list, vars, &f)) return 0;
  float mean = sum_of(&f) / (float)f.count, squares = 0.0f;
  const aslc_cell *at = list, *e = 0;
  while (next_element(&at, vars, &e) == ELEMENT) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TERM_CELLS);
    aslc_cell x;
    if (element_number(e, &x) == 1) squares += (aslc_rt_as_float(&x) - mean) * (aslc_rt_as_float(&x) - mean);
  }
  *out = aslc_rt_float_cell(sqrt_float(squares / ((float)f.count - 1.0f)));
  return 1;
}

/* The middle number, or the mean of the two middle ones, of a list of
 * numbers only (Jason reports an empty list or another element). */
static __attribute__((noinline)) uint32_t median(const aslc_program *p, const aslc_cell *list, const aslc_cell *vars,
                                                 aslc_cell *out) {
  fold f;
  if (!fold_list(p, list, vars, &f)) return 0;
  if (f.count == 0 || f.others > 0) return unsupported(p);
  aslc_cell sorted[ASLC_SCRATCH_CELLS];
  if (f.count > ASLC_SCRATCH_CELLS) {
    aslc_rt_fault(p, ASLC_FAULT_TERM_TOO_LARGE);
    return 0;
  }
  const aslc_cell *at = list, *e = 0;
  uint32_t n = 0;
  while (n < f.count && next_element(&at, vars, &e) == ELEMENT) {
    ASLC_LOOP_CONSTANT(ASLC_SCRATCH_CELLS);
    aslc_cell x;
    element_number(e, &x);
    uint32_t k = n++;
    for (; k > 0 && less(&x, &sorted[k - 1]); --k) { /* insertion, stable as Java's sort */
      ASLC_LOOP_CONSTANT(ASLC_SCRATCH_CELLS);
      sorted[k] = sorted[k - 1];
    }
    sorted[k] = x;
  }
  if (n % 2) {
    *out = sorted[n / 2];
    return 1;
  }
  const aslc_cell *a = &sorted[n / 2 - 1], *b = &sorted[n / 2];
  if (a->tag == ASLC_INT && b->tag == ASLC_INT) {
    int64_t s = (int64_t)(int32_t)a->value + (int32_t)b->value;
    *out = s % 2 == 0 ? aslc_rt_int_cell((int32_t)(s / 2)) : aslc_rt_float_cell((float)s * 0.5f);
  } else {
    float s = aslc_rt_as_float(a) + aslc_rt_as_float(b);
    *out = aslc_rt_float_cell(s == __builtin_inff() || s == -__builtin_inff() ? aslc_rt_as_float(a) * 0.5f + aslc_rt_as_float(b) * 0.5f : s * 0.5f);
  }
  return 1;
}

/* Characters as Java counts them: UTF-16 units, two for a character
 * beyond the BMP (a four-byte sequence of UTF-8). */
static int32_t utf16_length(const char *s) {
  int32_t n = 0;
  for (; *s; ++s) {
    ASLC_LOOP_BOUND(ASLC_BOUND_TEXT);
    unsigned char c = (unsigned char)*s;
    if ((c & 0xC0u) != 0x80u) n += c >= 0xF0u ? 2 : 1;
  }
  return n;
}

static uint32_t list_function(const aslc_program *p, uint32_t id, const aslc_cell *list, const aslc_cell *vars,
                              aslc_cell *out) {
  if (id == ASLC_FN_MEDIAN) return median(p, list, vars, out);
  if (id == ASLC_FN_STD_DEV) return std_dev(p, list, vars, out);
  fold f;
  if (!fold_list(p, list, vars, &f)) return 0;
  switch (id) {
    case ASLC_FN_MAX:
    case ASLC_FN_MAX_LIST:
      if (!f.has_max) return unsupported(p); /* Jason: Double.MIN_VALUE */
      *out = f.max;
      return 1;
    case ASLC_FN_MIN:
    case ASLC_FN_MIN_LIST:
      if (!f.has_min) return unsupported(p); /* Jason: Double.MAX_VALUE */
      *out = f.min;
      return 1;
    case ASLC_FN_SUM:
      if (f.floats) *out = aslc_rt_float_cell(f.sum);
      else if (f.int_sum >= INT32_MIN && f.int_sum <= INT32_MAX) *out = aslc_rt_int_cell((int32_t)f.int_sum);
      else return unsupported(p); /* exact in Jason's doubles, beyond 32 bits here */
      return 1;
    case ASLC_FN_MEAN:
      if (f.count == 0) return unsupported(p); /* Jason reports the empty list */
      /* fall through */
    case ASLC_FN_AVERAGE: *out = aslc_rt_float_cell(sum_of(&f) / (float)f.count); return 1; /* none: 0 / 0, NaN */
    default: /* ASLC_FN_LENGTH */ *out = aslc_rt_int_cell((int32_t)f.elements); return 1;
  }
}

/* Math.max and Math.min: NaN if either is, -0.0 below 0.0. */
static aslc_cell larger(const aslc_cell *a, const aslc_cell *b, bool max) {
  float x = aslc_rt_as_float(a), y = aslc_rt_as_float(b);
  if (x != x) return *a;
  if (y != y) return *b;
  if (x == y && x == 0.0f) return ((bits_of(x) >> 31) != 0) == max ? *b : *a; /* prefer the zero of the right sign */
  if (less(a, b)) return max ? *b : *a;
  if (less(b, a)) return max ? *a : *b;
  return *a;
}

/* Inlined into each function's entry point below with its id a constant,
 * so that each keeps only its own code. */
static inline __attribute__((always_inline)) uint32_t evaluate(const aslc_program *p, uint32_t id, const aslc_cell *args,
                                                              const aslc_cell *list, const aslc_cell *vars,
                                                              aslc_cell *out) {
  switch (id) {
    case ASLC_FN_E: *out = aslc_rt_float_cell(2.7182817459106445f); return 1;
    case ASLC_FN_PI: *out = aslc_rt_float_cell(kPi); return 1;
    case ASLC_FN_MAX:
    case ASLC_FN_MIN:
      /* Jason: two numbers, else the list of the first argument. */
      if (numeric(&args[0]) && numeric(&args[1])) {
        *out = larger(&args[0], &args[1], id == ASLC_FN_MAX);
        return 1;
      }
      if (args[0].tag == ASLC_CONS || args[0].tag == ASLC_NIL) { /* then `list` is the first argument */
        return list_function(p, id, list, vars, out);
      }
      return unsupported(p);
    case ASLC_FN_LENGTH:
      if (args[0].tag == ASLC_STRING) {
        *out = aslc_rt_int_cell(utf16_length(p->strings[args[0].value]));
        return 1;
      }
      /* fall through */
    case ASLC_FN_MAX_LIST:
    case ASLC_FN_MIN_LIST:
    case ASLC_FN_SUM:
    case ASLC_FN_AVERAGE:
    case ASLC_FN_MEAN:
    case ASLC_FN_MEDIAN:
    case ASLC_FN_STD_DEV:
      if (!list) return unsupported(p); /* Jason: not a list */
      return list_function(p, id, list, vars, out);
    default: break;
  }
  /* One number. */
  if (!numeric(&args[0])) return unsupported(p);
  bool is_int = args[0].tag == ASLC_INT;
  int32_t i = (int32_t)args[0].value;
  float x = aslc_rt_as_float(&args[0]);
  switch (id) {
    case ASLC_FN_ABS:
      if (!is_int) *out = aslc_rt_float_cell(float_of(args[0].value & 0x7FFFFFFFu));
      else if (i == INT32_MIN) return unsupported(p); /* 2^31: exact in Jason, beyond 32 bits here */
      else *out = aslc_rt_int_cell(i < 0 ? -i : i);
      return 1;
    case ASLC_FN_ROUND:
      if (is_int) *out = args[0];
      else return round_to(p, x, out);
      return 1;
    case ASLC_FN_FLOOR:
    case ASLC_FN_CEIL:
      if (is_int) *out = args[0];
      else if (!small(x) || x != x || x == 0.0f) *out = whole(x); /* whole already (-0.0 too), or NaN */
      else *out = whole(id == ASLC_FN_FLOOR ? floor_small(x) : -floor_small(-x)); /* ceil(-0.5) is -0.0 */
      return 1;
    case ASLC_FN_SQRT: *out = aslc_rt_float_cell(sqrt_float(x)); return 1;
    case ASLC_FN_LOG: *out = aslc_rt_float_cell(log_float(x)); return 1;
    default: return trigonometric(p, id, x, out);
  }
}

/* One entry point per function: a program's generated dispatcher
 * (codegen/Emitter.cpp) calls those it uses, so only their code is linked. */
#define ASLC_FUNCTION_ENTRY(name, id)                                                                            \
  uint32_t aslc_rt_fn_##name(const aslc_program *p, const aslc_cell *args, const aslc_cell *list, const aslc_cell *vars, \
                             aslc_cell *out) {                                                                   \
    return evaluate(p, id, args, list, vars, out);                                                               \
  }
ASLC_FUNCTION_ENTRY(abs, ASLC_FN_ABS)
ASLC_FUNCTION_ENTRY(max, ASLC_FN_MAX)
ASLC_FUNCTION_ENTRY(min, ASLC_FN_MIN)
ASLC_FUNCTION_ENTRY(max_list, ASLC_FN_MAX_LIST)
ASLC_FUNCTION_ENTRY(min_list, ASLC_FN_MIN_LIST)
ASLC_FUNCTION_ENTRY(round, ASLC_FN_ROUND)
ASLC_FUNCTION_ENTRY(floor, ASLC_FN_FLOOR)
ASLC_FUNCTION_ENTRY(ceil, ASLC_FN_CEIL)
ASLC_FUNCTION_ENTRY(sqrt, ASLC_FN_SQRT)
ASLC_FUNCTION_ENTRY(log, ASLC_FN_LOG)
ASLC_FUNCTION_ENTRY(sin, ASLC_FN_SIN)
ASLC_FUNCTION_ENTRY(cos, ASLC_FN_COS)
ASLC_FUNCTION_ENTRY(tan, ASLC_FN_TAN)
ASLC_FUNCTION_ENTRY(asin, ASLC_FN_ASIN)
ASLC_FUNCTION_ENTRY(acos, ASLC_FN_ACOS)
ASLC_FUNCTION_ENTRY(atan, ASLC_FN_ATAN)
ASLC_FUNCTION_ENTRY(e, ASLC_FN_E)
ASLC_FUNCTION_ENTRY(pi, ASLC_FN_PI)
ASLC_FUNCTION_ENTRY(sum, ASLC_FN_SUM)
ASLC_FUNCTION_ENTRY(average, ASLC_FN_AVERAGE)
ASLC_FUNCTION_ENTRY(mean, ASLC_FN_MEAN)
ASLC_FUNCTION_ENTRY(median, ASLC_FN_MEDIAN)
ASLC_FUNCTION_ENTRY(std_dev, ASLC_FN_STD_DEV)
ASLC_FUNCTION_ENTRY(length, ASLC_FN_LENGTH)

uint32_t aslc_rt_function(const aslc_program *p, uint32_t id, const aslc_cell *args, const aslc_cell *list,
                          const aslc_cell *vars, aslc_cell *out) {
  switch (id) {
    case ASLC_FN_ABS: return aslc_rt_fn_abs(p, args, list, vars, out);
    case ASLC_FN_MAX: return aslc_rt_fn_max(p, args, list, vars, out);
    case ASLC_FN_MIN: return aslc_rt_fn_min(p, args, list, vars, out);
    case ASLC_FN_MAX_LIST: return aslc_rt_fn_max_list(p, args, list, vars, out);
    case ASLC_FN_MIN_LIST: return aslc_rt_fn_min_list(p, args, list, vars, out);
    case ASLC_FN_ROUND: return aslc_rt_fn_round(p, args, list, vars, out);
    case ASLC_FN_FLOOR: return aslc_rt_fn_floor(p, args, list, vars, out);
    case ASLC_FN_CEIL: return aslc_rt_fn_ceil(p, args, list, vars, out);
    case ASLC_FN_SQRT: return aslc_rt_fn_sqrt(p, args, list, vars, out);
    case ASLC_FN_LOG: return aslc_rt_fn_log(p, args, list, vars, out);
    case ASLC_FN_SIN: return aslc_rt_fn_sin(p, args, list, vars, out);
    case ASLC_FN_COS: return aslc_rt_fn_cos(p, args, list, vars, out);
    case ASLC_FN_TAN: return aslc_rt_fn_tan(p, args, list, vars, out);
    case ASLC_FN_ASIN: return aslc_rt_fn_asin(p, args, list, vars, out);
    case ASLC_FN_ACOS: return aslc_rt_fn_acos(p, args, list, vars, out);
    case ASLC_FN_ATAN: return aslc_rt_fn_atan(p, args, list, vars, out);
    case ASLC_FN_E: return aslc_rt_fn_e(p, args, list, vars, out);
    case ASLC_FN_PI: return aslc_rt_fn_pi(p, args, list, vars, out);
    case ASLC_FN_SUM: return aslc_rt_fn_sum(p, args, list, vars, out);
    case ASLC_FN_AVERAGE: return aslc_rt_fn_average(p, args, list, vars, out);
    case ASLC_FN_MEAN: return aslc_rt_fn_mean(p, args, list, vars, out);
    case ASLC_FN_MEDIAN: return aslc_rt_fn_median(p, args, list, vars, out);
    case ASLC_FN_STD_DEV: return aslc_rt_fn_std_dev(p, args, list, vars, out);
    case ASLC_FN_LENGTH: return aslc_rt_fn_length(p, args, list, vars, out);
    case ASLC_FN_RANDOM: return aslc_rt_fn_random(p, args, list, vars, out);
    case ASLC_FN_RANDOM_SCALED: return aslc_rt_fn_random_scaled(p, args, list, vars, out);
    case ASLC_FN_TIME: return aslc_rt_fn_time(p, args, list, vars, out);
    default: return unsupported(p);
  }
}
