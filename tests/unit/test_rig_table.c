/* The measured-table parser of skog-rig and skog-fit
 * (tools/rig-common/rig_table.c, docs/formats/tables.md): a good table reads
 * with its units converted to SI; every kind of bad table fails with its
 * code and a message that names the file and the line. The parser is
 * included whole, as the fuzz target does. */
#include "test_util.h"

#include <string.h>

#include "../../tools/rig-common/rig_table.c"

static rig_table *parse_ok(const char *text) {
  skog_error err = {0, ""};
  rig_table *t = NULL;
  int rc = rig_table_parse(text, strlen(text), "t.csv", &t, &err);
  if (rc != SKOG_OK) print_error("unexpected failure: %s\n", err.message);
  assert_int_equal(rc, SKOG_OK);
  assert_non_null(t);
  return t;
}

/* Fails with code and a message that starts with prefix ("t.csv:LINE: ...")
 * and contains needle. */
static void parse_bad(const char *text, size_t n, int code, const char *prefix, const char *needle) {
  skog_error err = {0, ""};
  rig_table *t = (rig_table *)1;
  int rc = rig_table_parse(text, n, "t.csv", &t, &err);
  if (rc != code || strncmp(err.message, prefix, strlen(prefix)) != 0 ||
      (needle && !strstr(err.message, needle)))
    print_error("rc %d (want %d), message '%s' (want prefix '%s' and '%s')\n", rc, code,
                err.message, prefix, needle ? needle : "");
  assert_int_equal(rc, code);
  assert_null(t);
  assert_int_equal(err.code, code);
  assert_true(strncmp(err.message, prefix, strlen(prefix)) == 0);
  if (needle) assert_non_null(strstr(err.message, needle));
  assert_null(strchr(err.message, '\n')); /* one line */
}
#define BAD(text, code, prefix, needle) parse_bad(text, strlen(text), code, prefix, needle)

static void test_good_table(void **state) {
  (void)state;
  rig_table *t = parse_ok(
      "\xEF\xBB\xBF# a comment\r\n"
      "#: test = cleat\r\n"
      "#: height = 50 mm\r\n"
      "\r\n"
      "Deflection , fz,fx\r\n"
      " mm, kN ,N\r\n"
      "5,0.5,-1\r\n"
      "\t10 , 1.25e0 , 2.\r\n"
      "# a comment between rows\n"
      "15,2,.5");
  assert_int_equal(t->ncol, 3);
  assert_string_equal(t->col[0].name, "deflection"); /* names are lower case */
  assert_int_equal(t->col[0].dim, RIG_DIM_LENGTH);
  assert_int_equal(t->header_line, 5);
  assert_int_equal(t->units_line, 6);
  assert_int_equal((int)t->nrow, 3);
  /* SI: mm to m and kN to N are exact decimal scalings; 1e-15 relative is
   * a few ulps of the products */
  assert_near(rig_table_at(t, 0, 0), 0.005, 1e-17);
  assert_near(rig_table_at(t, 1, 1), 1250, 1e-12);
  assert_near(rig_table_at(t, 2, 2), 0.5, 0);
  assert_near(rig_table_at(t, 0, 2), -1, 0);
  assert_int_equal(t->line[0], 7);
  assert_int_equal(t->line[2], 10);
  int idx;
  skog_error err = {0, ""};
  assert_int_equal(rig_table_column(t, "FZ", RIG_DIM_FORCE, 1, &idx, &err), SKOG_OK);
  assert_int_equal(idx, 1);
  assert_int_equal(rig_table_column(t, "area", RIG_DIM_AREA, 0, &idx, &err), SKOG_OK);
  assert_int_equal(idx, -1);
  double h;
  assert_int_equal(rig_table_attr_quantity(t, "height", RIG_DIM_LENGTH, 0, &h, &err), SKOG_OK);
  assert_near(h, 0.05, 1e-17);
  assert_int_equal(rig_table_attr_quantity(t, "offset", RIG_DIM_LENGTH, 7, &h, &err), SKOG_OK);
  assert_near(h, 7, 0); /* absent: the default */
  assert_string_equal(rig_table_attr(t, "TEST")->value, "cleat");
  assert_int_equal(rig_table_attr(t, "test")->line, 2);
  rig_table_free(t);
}

static void test_lookup_errors(void **state) {
  (void)state;
  rig_table *t = parse_ok("#: height = 5 furlong\n#: offset = x mm\n#: pressure = 2 m\n"
                          "deflection,fz\nmm,mm\n1,2\n");
  skog_error err = {0, ""};
  int idx;
  double v;
  /* a column of the wrong dimension names the units line */
  assert_int_equal(rig_table_column(t, "fz", RIG_DIM_FORCE, 1, &idx, &err), SKOG_EFORMAT);
  assert_string_equal(err.message, "t.csv:5: fz: unit 'mm' is not a force (for example 'N')");
  /* a missing required column names the header line and lists what is there */
  assert_int_equal(rig_table_column(t, "area", RIG_DIM_AREA, 1, &idx, &err), SKOG_EKEY);
  assert_string_equal(err.message, "t.csv:4: no column 'area' (the header has: deflection, fz)");
  assert_int_equal(rig_table_attr_quantity(t, "height", RIG_DIM_LENGTH, 0, &v, &err), SKOG_EFORMAT);
  assert_true(strncmp(err.message, "t.csv:1: height: unknown unit 'furlong'", 39) == 0);
  assert_int_equal(rig_table_attr_quantity(t, "offset", RIG_DIM_LENGTH, 0, &v, &err), SKOG_EFORMAT);
  assert_true(strncmp(err.message, "t.csv:2: offset: 'x mm' is not a number", 39) == 0);
  assert_int_equal(rig_table_attr_quantity(t, "pressure", RIG_DIM_PRESSURE, 0, &v, &err), SKOG_EFORMAT);
  assert_string_equal(err.message, "t.csv:3: pressure: unit 'm' is not a pressure");
  static const char *const known[] = {"height", "offset", NULL};
  assert_int_equal(rig_table_check_attrs(t, known, &err), SKOG_EKEY);
  assert_string_equal(err.message, "t.csv:3: pressure: unknown attribute (known: height, offset)");
  rig_table_free(t);
}

static void test_bad_tables(void **state) {
  (void)state;
  /* empty, blank, comments only: no header, at the last line */
  parse_bad("", 0, SKOG_EFORMAT, "t.csv:1: empty table: no header row", NULL);
  BAD("\n\n", SKOG_EFORMAT, "t.csv:2: empty table", NULL);
  BAD("# one\n#: test = flat\n# three\n", SKOG_EFORMAT, "t.csv:3: empty table: no header row", NULL);
  /* the header and no units row */
  BAD("deflection,fz\n", SKOG_EFORMAT, "t.csv:1: no units row after the header", NULL);
  /* numbers where the units belong: the units header is missing */
  BAD("deflection,fz\n0.01,100\n0.02,300\n", SKOG_EFORMAT, "t.csv:2: missing units row",
      "'0.01' where the unit of 'deflection' belongs");
  /* numbers where the header belongs */
  BAD("0.01,100\n", SKOG_EFORMAT, "t.csv:1: missing header row", "'0.01'");
  /* header and units, no data */
  BAD("deflection,fz\nm,N\n# nothing\n", SKOG_EFORMAT, "t.csv:3: no data rows after the units row (line 2)", NULL);
  /* the first column must increase: equal or smaller names both lines */
  BAD("deflection,fz\nmm,N\n10,1\n20,2\n20,3\n", SKOG_EFORMAT,
      "t.csv:5: deflection: 20 mm is not greater than 20 mm on line 4", "must increase");
  BAD("deflection,fz\nm,N\n0.01,1\n# c\n0.03,2\n0.02,3\n", SKOG_EFORMAT,
      "t.csv:6: deflection: 0.02 m is not greater than 0.03 m on line 5", NULL);
  /* not numbers */
  BAD("deflection,fz\nm,N\n0.01,abc\n", SKOG_EFORMAT, "t.csv:3: fz: 'abc' is not a number", NULL);
  BAD("deflection,fz\nm,N\n0.01,nan\n", SKOG_EFORMAT, "t.csv:3: fz: 'nan' is not a number", NULL);
  BAD("deflection,fz\nm,N\n0.01,inf\n", SKOG_EFORMAT, "t.csv:3: fz: 'inf' is not a number", NULL);
  BAD("deflection,fz\nm,N\n0.01,0x10\n", SKOG_EFORMAT, "t.csv:3: fz: '0x10' is not a number", NULL);
  /* a decimal comma splits the field */
  BAD("deflection,fz\nm,N\n0.01,1,5\n", SKOG_EFORMAT, "t.csv:3: 3 fields, the header has 2", NULL);
  BAD("deflection,fz\nm,N\n0.01;100\n", SKOG_EFORMAT, "t.csv:3: deflection: '0.01;100' is not a number", NULL);
  BAD("deflection,fz\nm,N\n0.01,\n", SKOG_EFORMAT, "t.csv:3: fz: empty field", NULL);
  BAD("deflection,fz\nm,N\n0.01,1e999\n", SKOG_ERANGE, "t.csv:3: fz: '1e999' is too large", NULL);
  BAD("deflection,fz\nm,kN\n0.01,1e306\n", SKOG_ERANGE, "t.csv:3: fz: '1e306' is too large", NULL);
  /* field counts */
  BAD("deflection,fz\nm,N\n0.01\n", SKOG_EFORMAT, "t.csv:3: 1 field, the header has 2", NULL);
  BAD("deflection,fz\nm\n", SKOG_EFORMAT, "t.csv:2: the units row has 1 field, the header 2", NULL);
  BAD("deflection,fz\nm,\n", SKOG_EFORMAT, "t.csv:2: fz: no unit (write '-' for none)", NULL);
  BAD("deflection,fz\nm,N,N\n", SKOG_EFORMAT, "t.csv:2: the units row has 3 fields, the header 2", NULL);
  /* units and names */
  BAD("deflection,fz\nm,lbf\n", SKOG_EFORMAT, "t.csv:2: fz: unknown unit 'lbf' (known: -, m,", NULL);
  BAD("deflection,Deflection\nm,m\n", SKOG_EFORMAT, "t.csv:1: deflection: duplicate column (columns 1 and 2)", NULL);
  BAD("deflection,,fz\n", SKOG_EFORMAT, "t.csv:1: column 2 of the header has no name", NULL);
  BAD("deflection,f z\n", SKOG_EFORMAT, "t.csv:1: column name 'f z' is not letters", NULL);
  /* attributes */
  BAD("#: test\n", SKOG_EFORMAT, "t.csv:1: attribute ' test' is not '#: key = value'", NULL);
  BAD("#: test = flat\n#: TEST = cleat\n", SKOG_EFORMAT, "t.csv:2: test: duplicate attribute (first at line 1)", NULL);
  BAD("#: test =\n", SKOG_EFORMAT, "t.csv:1: test: no value after '='", NULL);
  /* bytes */
  static const char nul[] = "deflection,fz\nm,N\n0.01,\0\n";
  parse_bad(nul, sizeof nul - 1, SKOG_EFORMAT, "t.csv:3: NUL byte at column 6", NULL);
  BAD("deflection,fz\nm,N\r\r\n", SKOG_EFORMAT, "t.csv:2: control character 0x0d at column 4", NULL);
  char longline[1100];
  memset(longline, '#', sizeof longline);
  longline[sizeof longline - 1] = '\0';
  BAD(longline, SKOG_EFORMAT, "t.csv:1: line longer than 1024 bytes", NULL);
}

static void test_numbers(void **state) {
  (void)state;
  static const char *const good[] = {"72", "-1", "+0.5", ".5", "5.", "1e5", "1.09E-4", "0"};
  static const double want[] = {72, -1, 0.5, 0.5, 5, 1e5, 1.09e-4, 0};
  for (size_t k = 0; k < sizeof good / sizeof good[0]; k++) {
    double v = -99;
    assert_int_equal(tool_parse_number(good[k], strlen(good[k]), &v), 0);
    assert_true(v == want[k]); /* strtod is correctly rounded: exact */
  }
  static const char *const bad[] = {"", ".", "-", "e5", "1e", "1e+", "nan", "inf", "0x1",
                                    "1,5", " 1", "1 ", "1.2.3", "--1"};
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
    double v;
    assert_int_equal(tool_parse_number(bad[k], strlen(bad[k]), &v), -1);
  }
  double v;
  assert_int_equal(tool_parse_number("1e400", 5, &v), -2);
  assert_int_equal(tool_parse_number("-1e400", 6, &v), -2);
  assert_int_equal(tool_parse_number("1e-400", 6, &v), 0); /* underflow to 0 is a number */
}

static void test_load_names_the_path(void **state) {
  (void)state;
  skog_error err = {0, ""};
  rig_table *t = NULL;
  assert_int_equal(rig_table_load("/nonexistent/dir/x.csv", &t, &err), SKOG_EIO);
  assert_null(t);
  assert_true(strncmp(err.message, "/nonexistent/dir/x.csv: cannot open:", 36) == 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_good_table),
      cmocka_unit_test(test_lookup_errors),
      cmocka_unit_test(test_bad_tables),
      cmocka_unit_test(test_numbers),
      cmocka_unit_test(test_load_names_the_path),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
