/* skog-log's bounded walker on skog.soil_state_t (SKOG_SOIL, skog-sim
 * --soil): a message encoded by lcm-gen's C walks to the same values in
 * the order of the .lcm file; every truncation, trailing bytes, a negative
 * ntyres and an ntyres that would run past the message are refused before
 * anything is read past the end (the size checks that lcm-gen's own
 * decoder does not make); the columns are named by field and tyre. */
#include <stdlib.h>
#include <string.h>

#include "skog_soil_state_t.h"
#include "sl_cmd.h"
#include "test_util.h"

typedef struct {
  double v[256];
  uint64_t n;
} values;

static int grab(void *user, uint64_t column, const sl_field *f, const sl_value *v) {
  (void)f;
  values *x = user;
  if (column < 256) x->v[column] = (v->prim == SL_FLOAT || v->prim == SL_DOUBLE) ? v->d : (double)v->i;
  x->n = column + 1;
  return 0;
}

static uint8_t *encode(int n, int *size) {
  double a[4][8];
  int32_t on[8];
  for (int i = 0; i < n; i++) {
    for (int c = 0; c < 4; c++) a[c][i] = 0.001 * (i + 1) + c;
    on[i] = 40 + i;
  }
  skog_soil_state_t m = {2000, 1, 0.5, (int16_t)n, a[0], a[1], a[2], a[3], on, 0.125, 9000.5, 11248};
  *size = skog_soil_state_t_encoded_size(&m);
  uint8_t *b = malloc((size_t)*size + 8);
  assert_non_null(b);
  assert_int_equal(skog_soil_state_t_encode(b, 0, *size, &m), *size);
  return b;
}

static void test_soil_walk(void **state) {
  (void)state;
  sl_registry reg;
  assert_int_equal(sl_registry_init(&reg), 0);
  const sl_type *t = sl_registry_find_name(&reg, "skog.soil_state_t");
  assert_non_null(t);
  assert_true(t->decodable);
  assert_int_equal(t->utime_field, 0);
  assert_int_equal(t->distance_field, 2);
  const int n = 8;
  int size;
  uint8_t *b = encode(n, &size);
  values *x = calloc(1, sizeof *x);
  char why[128];
  sl_shape shape;
  assert_int_equal(sl_walk(t, b, (size_t)size, &shape, grab, x, why, sizeof why), 0);
  /* utime step distance ntyres, 5 arrays of n, 3 scalars */
  assert_int_equal(shape.ncolumns, 4 + 5 * n + 3);
  assert_true(x->v[0] == 2000 && x->v[2] == 0.5 && x->v[3] == n);
  for (int i = 0; i < n; i++) {
    for (int c = 0; c < 4; c++) assert_true(x->v[4 + c * n + i] == 0.001 * (i + 1) + c);
    assert_true(x->v[4 + 4 * n + i] == 40 + i);
  }
  assert_true(x->v[4 + 5 * n] == 0.125 && x->v[5 + 5 * n] == 9000.5 && x->v[6 + 5 * n] == 11248);
  char name[160];
  sl_column_name(t, &shape, 4 + 3 * n + 2, name, sizeof name);
  assert_string_equal(name, "rut_depth[2]");

  /* every truncation, and a byte too many */
  for (int len = 0; len < size; len++)
    assert_int_equal(sl_walk(t, b, (size_t)len, NULL, NULL, NULL, why, sizeof why), -1);
  b[size] = 0;
  assert_int_equal(sl_walk(t, b, (size_t)size + 1, NULL, NULL, NULL, why, sizeof why), -1);

  /* ntyres, the 2 bytes after utime, step and distance, lying */
  uint8_t *nt = b + 8 + 8 + 8 + 8;
  nt[0] = 0x7f, nt[1] = 0xff; /* 32767 tyres in a message of 8 */
  assert_int_equal(sl_walk(t, b, (size_t)size, NULL, NULL, NULL, why, sizeof why), -1);
  assert_non_null(strstr(why, "sinkage"));
  nt[0] = 0xff, nt[1] = 0xff; /* -1 */
  assert_int_equal(sl_walk(t, b, (size_t)size, NULL, NULL, NULL, why, sizeof why), -1);
  nt[0] = 0, nt[1] = (uint8_t)(n + 1); /* one more than there is */
  assert_int_equal(sl_walk(t, b, (size_t)size, NULL, NULL, NULL, why, sizeof why), -1);
  nt[0] = 0, nt[1] = (uint8_t)(n - 1); /* one fewer: the bytes do not line up */
  assert_int_equal(sl_walk(t, b, (size_t)size, NULL, NULL, NULL, why, sizeof why), -1);
  free(b);

  /* no tyres: the scalars alone */
  b = encode(0, &size);
  assert_int_equal(sl_walk(t, b, (size_t)size, &shape, NULL, NULL, why, sizeof why), 0);
  assert_int_equal(shape.ncolumns, 4 + 3);
  free(b);
  free(x);
  sl_registry_free(&reg);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_soil_walk),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
