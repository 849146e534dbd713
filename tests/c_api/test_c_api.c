/* The C interface, called from C as a plugin host would call it. One ctest
 * per case: `test_c_api CASE`. Two more modes print what the command-line
 * tools print, for compare_with_cli.cmake:
 *   test_c_api print_fence_json PART [OPTIONS_JSON]
 *   test_c_api print_trap_json PART [OPTIONS_JSON]
 *   test_c_api print_analysis_json PART
 * which print the JSON line and exit with the tools' status (0 designed,
 * 1 no design). PARTFEED_DATA_DIR is the project's data directory. */

/* pthreads, for the one case that runs calls on two threads. */
#define _POSIX_C_SOURCE 200809L

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "partfeed/partfeed.h"

static int failures = 0;

#define CHECK(condition)                                                         \
  do {                                                                           \
    if (!(condition)) {                                                          \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #condition); \
      ++failures;                                                                \
    }                                                                            \
  } while (0)

/* Checks a call's status, and shows the last error when it is not the one
 * expected. */
#define CHECK_STATUS(call, expected) check_status((call), (expected), #call, __FILE__, __LINE__)

static void check_status(partfeed_status got, partfeed_status expected, const char* call, const char* file, int line) {
  if (got != expected) {
    fprintf(stderr, "%s:%d: %s returned %s, expected %s (last error: \"%s\")\n", file, line, call,
            partfeed_status_name(got), partfeed_status_name(expected), partfeed_last_error_message());
    ++failures;
  }
}

#define CHECK_CONTAINS(text, part) check_contains((text), (part), __FILE__, __LINE__)

static void check_contains(const char* text, const char* part, const char* file, int line) {
  if (text == NULL || strstr(text, part) == NULL) {
    fprintf(stderr, "%s:%d: expected \"%s\" in \"%s\"\n", file, line, part, text ? text : "(NULL)");
    ++failures;
  }
}

static const char* data_path(const char* relative) {
  static char path[4096];
  snprintf(path, sizeof path, "%s/%s", PARTFEED_DATA_DIR, relative);
  return path;
}

static partfeed_part* load(const char* relative) {
  partfeed_part* part = NULL;
  CHECK_STATUS(partfeed_part_from_file(data_path(relative), NULL, &part), PARTFEED_OK);
  CHECK(part != NULL);
  return part;
}

/* A bow tie: edges 0-1 and 2-3 cross. */
static const char bow_tie[] = "{\"vertices\": [[0, 0], [2, 2], [2, 0], [0, 2]]}";

/* ---- cases ---- */

static void test_version(void) {
  CHECK(strcmp(partfeed_version_string(), PARTFEED_VERSION_STRING) == 0);
  CHECK(PARTFEED_VERSION == PARTFEED_VERSION_MAJOR * 10000 + PARTFEED_VERSION_MINOR * 100 + PARTFEED_VERSION_PATCH);
}

static void test_status_names(void) {
  CHECK(strcmp(partfeed_status_name(PARTFEED_OK), "ok") == 0);
  CHECK(strcmp(partfeed_status_name(PARTFEED_NO_DESIGN), "no_design") == 0);
  CHECK(strcmp(partfeed_status_name(PARTFEED_INVALID_OPTION), "invalid_option") == 0);
  CHECK(strcmp(partfeed_status_name(PARTFEED_INTERNAL_ERROR), "internal_error") == 0);
  CHECK(strcmp(partfeed_status_name((partfeed_status)42), "unknown") == 0);
  /* The values are ABI. */
  CHECK(PARTFEED_OK == 0 && PARTFEED_NO_DESIGN == 1 && PARTFEED_PARSE_ERROR == 2 && PARTFEED_INVALID_PART == 3 &&
        PARTFEED_INVALID_OPTION == 4 && PARTFEED_LIMIT_EXCEEDED == 5 && PARTFEED_INVALID_ARGUMENT == 6 &&
        PARTFEED_OUT_OF_MEMORY == 7 && PARTFEED_INTERNAL_ERROR == 8);
}

static void test_fence_seed(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_fence_design* design = NULL;
  char* json = NULL;
  char* text = NULL;
  CHECK_STATUS(partfeed_design_fences(part, NULL, &design), PARTFEED_OK);
  CHECK(strcmp(partfeed_last_error_message(), "") == 0);
  CHECK_STATUS(partfeed_fence_design_json(design, &json), PARTFEED_OK);
  CHECK_CONTAINS(json, "\"status\":\"designed\"");
  CHECK_CONTAINS(json, "\"verified\":true");
  CHECK_CONTAINS(json, "\"part\":\"seed000_example\"");
  CHECK_CONTAINS(json, "\"orientation\":3");
  CHECK_STATUS(partfeed_fence_design_text(design, &text), PARTFEED_OK);
  CHECK_CONTAINS(text, "seed000_example");
  partfeed_string_free(text);
  partfeed_string_free(json);
  partfeed_fence_design_free(design);
  partfeed_part_free(part);
}

static void test_fence_options(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_fence_design* design = NULL;
  char* json = NULL;
  /* "{}" is the defaults; every key is accepted. */
  CHECK_STATUS(partfeed_design_fences(part, " {} ", &design), PARTFEED_OK);
  partfeed_fence_design_free(design);
  CHECK_STATUS(partfeed_design_fences(part,
                                      "{\"min_fence_angle_degrees\": 5, \"max_fence_angle_degrees\": 80,"
                                      " \"fence_friction\": 0.1, \"final_edge\": null, \"unconstrained\": false,"
                                      " \"tail_lag_degrees\": 1, \"min_tolerance_degrees\": 2,"
                                      " \"optimisation_precision_degrees\": 0.001, \"max_fences\": 20,"
                                      " \"max_states\": 1000000}",
                                      &design),
               PARTFEED_OK);
  partfeed_fence_design_free(design);
  /* A push plan. */
  CHECK_STATUS(partfeed_design_fences(part, "{\"unconstrained\": true}", &design), PARTFEED_OK);
  CHECK_STATUS(partfeed_fence_design_json(design, &json), PARTFEED_OK);
  CHECK_CONTAINS(json, "\"wall\":\"none\"");
  partfeed_string_free(json);
  /* It has no belt to be drawn on. */
  CHECK_STATUS(partfeed_fence_design_svg(design, NULL, &json), PARTFEED_INVALID_ARGUMENT);
  CHECK(json == NULL);
  CHECK_CONTAINS(partfeed_last_error_message(), "push plan");
  partfeed_fence_design_free(design);
  partfeed_part_free(part);
}

static void test_fence_no_design(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_fence_design* design = NULL;
  char* json = NULL;
  char* svg = NULL;
  CHECK_STATUS(partfeed_design_fences(part, "{\"min_tolerance_degrees\": 60}", &design), PARTFEED_NO_DESIGN);
  CHECK(design != NULL);
  /* No design is a result, not an error. */
  CHECK(strcmp(partfeed_last_error_message(), "") == 0);
  CHECK_STATUS(partfeed_fence_design_json(design, &json), PARTFEED_OK);
  CHECK_CONTAINS(json, "\"status\":\"no_design\"");
  CHECK_CONTAINS(json, "60 degrees");
  CHECK_STATUS(partfeed_fence_design_svg(design, NULL, &svg), PARTFEED_INVALID_ARGUMENT);
  CHECK(svg == NULL);
  CHECK_CONTAINS(partfeed_last_error_message(), "no_design");
  partfeed_string_free(json);
  partfeed_fence_design_free(design);
  partfeed_part_free(part);
}

static void test_fence_limit_exceeded(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_fence_design* design = NULL;
  CHECK_STATUS(partfeed_design_fences(part, "{\"max_fences\": 2}", &design), PARTFEED_LIMIT_EXCEEDED);
  CHECK(design == NULL);
  CHECK(strlen(partfeed_last_error_message()) > 0);
  partfeed_part_free(part);
}

static void test_fence_svg(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_fence_design* design = NULL;
  char* svg = NULL;
  CHECK_STATUS(partfeed_design_fences(part, NULL, &design), PARTFEED_OK);
  CHECK_STATUS(partfeed_fence_design_svg(design, NULL, &svg), PARTFEED_OK);
  CHECK(svg != NULL && strncmp(svg, "<svg", 4) == 0);
  CHECK_CONTAINS(svg, "</svg>");
  partfeed_string_free(svg);
  CHECK_STATUS(partfeed_fence_design_svg(design, "{\"belt_width\": 20000}", &svg), PARTFEED_OK);
  CHECK(svg != NULL && strncmp(svg, "<svg", 4) == 0);
  partfeed_string_free(svg);
  /* Not wider than the part (its diameter is about 3500). */
  svg = (char*)"not NULL";
  CHECK_STATUS(partfeed_fence_design_svg(design, "{\"belt_width\": 100}", &svg), PARTFEED_INVALID_OPTION);
  CHECK(svg == NULL);
  CHECK_CONTAINS(partfeed_last_error_message(), "fence drawing options");
  CHECK_STATUS(partfeed_fence_design_svg(design, "{\"belt\": 100}", &svg), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "\"belt\"");
  partfeed_fence_design_free(design);
  partfeed_part_free(part);
}

static void test_trap_seed(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_trap_design* design = NULL;
  char* json = NULL;
  char* text = NULL;
  char* svg = NULL;
  CHECK_STATUS(partfeed_design_guillotine_trap(part, NULL, &design), PARTFEED_OK);
  CHECK_STATUS(partfeed_trap_design_json(design, &json), PARTFEED_OK);
  CHECK_CONTAINS(json, "\"status\":\"designed\"");
  CHECK_CONTAINS(json, "\"verified\":true");
  CHECK_CONTAINS(json, "\"preferred\":3");
  CHECK_STATUS(partfeed_trap_design_text(design, &text), PARTFEED_OK);
  CHECK_CONTAINS(text, "seed000_example");
  CHECK_STATUS(partfeed_trap_design_svg(design, "{}", &svg), PARTFEED_OK);
  CHECK(svg != NULL && strncmp(svg, "<svg", 4) == 0);
  CHECK_CONTAINS(svg, "</svg>");
  partfeed_string_free(svg);
  CHECK_STATUS(partfeed_trap_design_svg(design, "{\"scale\": 2}", &svg), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "\"scale\"");
  partfeed_string_free(text);
  partfeed_string_free(json);
  partfeed_trap_design_free(design);
  /* With options: a gap trap for orientation 1 (none exists for 3). */
  CHECK_STATUS(partfeed_design_guillotine_trap(part, "{\"orientation\": 1, \"gap_only\": true, \"min_trap_angle_degrees\": 0}",
                                               &design),
               PARTFEED_OK);
  CHECK_STATUS(partfeed_trap_design_json(design, &json), PARTFEED_OK);
  CHECK_CONTAINS(json, "\"gap_only\":true");
  CHECK_CONTAINS(json, "\"phi_deg\":90.0");
  partfeed_string_free(json);
  partfeed_trap_design_free(design);
  partfeed_part_free(part);
}

static void test_trap_no_trap(void) {
  partfeed_part* part = load("parts/rectangle_2x1.json");
  partfeed_trap_design* design = NULL;
  char* json = NULL;
  char* svg = NULL;
  CHECK_STATUS(partfeed_design_guillotine_trap(part, NULL, &design), PARTFEED_NO_DESIGN);
  CHECK(design != NULL);
  CHECK(strcmp(partfeed_last_error_message(), "") == 0);
  CHECK_STATUS(partfeed_trap_design_json(design, &json), PARTFEED_OK);
  CHECK_CONTAINS(json, "\"status\":\"no_trap\"");
  CHECK_CONTAINS(json, "\"reason\":\"parallel_stable_edges\"");
  CHECK_CONTAINS(json, "\"trap\":null");
  CHECK_STATUS(partfeed_trap_design_svg(design, NULL, &svg), PARTFEED_INVALID_ARGUMENT);
  CHECK(svg == NULL);
  CHECK_CONTAINS(partfeed_last_error_message(), "no_trap");
  partfeed_string_free(json);
  partfeed_trap_design_free(design);
  partfeed_part_free(part);
}

static void test_analysis(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  char* json = NULL;
  CHECK_STATUS(partfeed_part_analysis_json(part, &json), PARTFEED_OK);
  CHECK_CONTAINS(json, "\"part\":\"seed000_example\"");
  CHECK_CONTAINS(json, "\"stable_orientations\":[");
  partfeed_string_free(json);
  partfeed_part_free(part);
}

static void test_part_from_text(void) {
  partfeed_part* part = NULL;
  char* json = NULL;
  partfeed_fence_design* design = NULL;
  CHECK_STATUS(partfeed_part_from_text("{\"name\": \"triangle\", \"vertices\": [[0, 0], [4, 0], [\"1/2\", 3]]}", NULL,
                                       NULL, &part),
               PARTFEED_OK);
  CHECK_STATUS(partfeed_part_analysis_json(part, &json), PARTFEED_OK);
  CHECK_CONTAINS(json, "\"part\":\"triangle\"");
  partfeed_string_free(json);
  CHECK_STATUS(partfeed_design_fences(part, NULL, &design), PARTFEED_OK);
  partfeed_fence_design_free(design);
  partfeed_part_free(part);
  /* WKT; the name is the source's stem. */
  CHECK_STATUS(partfeed_part_from_text("POLYGON((0 0, 1950 0, 1250 3250, 575 3250, 0 2625, 0 0))", "parts/pentagon.wkt",
                                       "{\"symmetry_tolerance_degrees\": 0}", &part),
               PARTFEED_OK);
  CHECK_STATUS(partfeed_part_analysis_json(part, &json), PARTFEED_OK);
  CHECK_CONTAINS(json, "\"part\":\"pentagon\"");
  partfeed_string_free(json);
  partfeed_part_free(part);
}

static void test_warnings(void) {
  partfeed_part* part = NULL;
  char* json = NULL;
  CHECK_STATUS(partfeed_part_from_text("{\"vertices\": [[0, 0], [2, 0], [1, 2]], \"centre_of_mass\": [1, 1]}",
                                       "typo.json", NULL, &part),
               PARTFEED_OK);
  CHECK_STATUS(partfeed_part_warnings_json(part, &json), PARTFEED_OK);
  /* The whole array: the source named once. */
  CHECK(json != NULL && strcmp(json, "[\"typo.json: unknown key \\\"centre_of_mass\\\" ignored\"]") == 0);
  partfeed_string_free(json);
  partfeed_part_free(part);
  part = load("parts/seed000_example.json");
  CHECK_STATUS(partfeed_part_warnings_json(part, &json), PARTFEED_OK);
  CHECK(json != NULL && strcmp(json, "[]") == 0);
  partfeed_string_free(json);
  partfeed_part_free(part);
}

static void test_invalid_part(void) {
  partfeed_part* part = (partfeed_part*)&failures; /* not NULL: must come back NULL */
  CHECK_STATUS(partfeed_part_from_text(bow_tie, "bowtie.json", NULL, &part), PARTFEED_INVALID_PART);
  CHECK(part == NULL);
  CHECK_CONTAINS(partfeed_last_error_message(), "bowtie.json: ");
  CHECK_CONTAINS(partfeed_last_error_message(), "edge 0-1");
  CHECK_CONTAINS(partfeed_last_error_message(), "edge 2-3");
  /* Center of mass outside the hull. */
  CHECK_STATUS(partfeed_part_from_text("{\"vertices\": [[0, 0], [2, 0], [1, 2]], \"center_of_mass\": [5, 5]}", NULL,
                                       NULL, &part),
               PARTFEED_INVALID_PART);
  CHECK(part == NULL);
}

static void test_parse_error(void) {
  partfeed_part* part = NULL;
  CHECK_STATUS(partfeed_part_from_text("{\"vertices\": [[0, 0], [2, 0] [1, 2]]}", "broken.json", NULL, &part),
               PARTFEED_PARSE_ERROR);
  CHECK(part == NULL);
  CHECK_CONTAINS(partfeed_last_error_message(), "broken.json: invalid JSON");
  CHECK_STATUS(partfeed_part_from_text("", "empty.json", NULL, &part), PARTFEED_PARSE_ERROR);
  CHECK_STATUS(partfeed_part_from_text("POLYGON((0 0, 1 0))) junk", "bad.wkt", NULL, &part), PARTFEED_PARSE_ERROR);
  CHECK_CONTAINS(partfeed_last_error_message(), "bad.wkt");
}

static void test_missing_file(void) {
  partfeed_part* part = NULL;
  const char* path = data_path("parts/no_such_part.json");
  CHECK_STATUS(partfeed_part_from_file(path, NULL, &part), PARTFEED_PARSE_ERROR);
  CHECK(part == NULL);
  CHECK_CONTAINS(partfeed_last_error_message(), "cannot open ");
  CHECK_CONTAINS(partfeed_last_error_message(), path);
}

static void test_limit_exceeded(void) {
  partfeed_part* part = NULL;
  CHECK_STATUS(partfeed_part_from_text("{\"vertices\": [[0, 0], [\"1e5000\", 0], [1, 2]]}", "huge.json", NULL, &part),
               PARTFEED_LIMIT_EXCEEDED);
  CHECK(part == NULL);
  CHECK_CONTAINS(partfeed_last_error_message(), "vertices[1][0]");
}

static void test_unknown_option(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_part* other = NULL;
  partfeed_fence_design* fences = NULL;
  partfeed_trap_design* trap = NULL;
  CHECK_STATUS(partfeed_design_fences(part, "{\"max_fence_angle\": 80}", &fences), PARTFEED_INVALID_OPTION);
  CHECK(fences == NULL);
  CHECK_CONTAINS(partfeed_last_error_message(), "fence options: unknown key \"max_fence_angle\"");
  CHECK_CONTAINS(partfeed_last_error_message(), "max_fence_angle_degrees");
  CHECK_STATUS(partfeed_design_guillotine_trap(part, "{\"gap\": true}", &trap), PARTFEED_INVALID_OPTION);
  CHECK(trap == NULL);
  CHECK_CONTAINS(partfeed_last_error_message(), "trap options: unknown key \"gap\"");
  CHECK_STATUS(partfeed_part_from_file(data_path("parts/seed000_example.json"), "{\"symmetry\": 1}", &other),
               PARTFEED_INVALID_OPTION);
  CHECK(other == NULL);
  CHECK_CONTAINS(partfeed_last_error_message(), "part options: unknown key \"symmetry\"");
  /* A key given twice. */
  CHECK_STATUS(partfeed_design_guillotine_trap(part, "{\"orientation\": 1, \"orientation\": 3}", &trap),
               PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "duplicate key \"orientation\"");
  partfeed_part_free(part);
}

static void test_wrong_option_type(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_fence_design* fences = NULL;
  partfeed_trap_design* trap = NULL;
  CHECK_STATUS(partfeed_design_fences(part, "{\"max_fences\": \"10\"}", &fences), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "\"max_fences\": expected a non-negative integer, got \"10\"");
  CHECK_STATUS(partfeed_design_fences(part, "{\"max_fences\": -1}", &fences), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "\"max_fences\"");
  CHECK_STATUS(partfeed_design_fences(part, "{\"unconstrained\": 1}", &fences), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "\"unconstrained\": expected true or false");
  CHECK_STATUS(partfeed_design_fences(part, "{\"final_edge\": 2.5}", &fences), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "\"final_edge\": expected an integer");
  CHECK_STATUS(partfeed_design_guillotine_trap(part, "{\"orientation\": 3000000000}", &trap), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "\"orientation\": expected an integer");
  CHECK_STATUS(partfeed_design_guillotine_trap(part, "{\"min_trap_angle_degrees\": null}", &trap),
               PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "\"min_trap_angle_degrees\": null is not a value");
  CHECK(fences == NULL && trap == NULL);
  partfeed_part_free(part);
}

static void test_malformed_options(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_fence_design* fences = NULL;
  partfeed_trap_design* trap = NULL;
  CHECK_STATUS(partfeed_design_fences(part, "{\"max_fences\": 10", &fences), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "fence options: invalid JSON");
  CHECK_STATUS(partfeed_design_fences(part, "[1, 2]", &fences), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "expected a JSON object, got array");
  CHECK_STATUS(partfeed_design_guillotine_trap(part, "{\"orientation\": 1e400}", &trap), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "trap options: invalid JSON");
  CHECK_STATUS(partfeed_design_guillotine_trap(part, "{\"x\": [[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]}", &trap),
               PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "nested deeper");
  CHECK(fences == NULL && trap == NULL);
  partfeed_part_free(part);
}

static void test_option_out_of_range(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_part* other = NULL;
  partfeed_fence_design* fences = NULL;
  partfeed_trap_design* trap = NULL;
  CHECK_STATUS(partfeed_design_guillotine_trap(part, "{\"min_trap_angle_degrees\": 95}", &trap), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "trap options: the minimum trap angle must lie in [0, 90)");
  CHECK_STATUS(partfeed_design_guillotine_trap(part, "{\"orientation\": 9}", &trap), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "numbered 1 to 4");
  CHECK_STATUS(partfeed_design_fences(part, "{\"max_fence_angle_degrees\": 120}", &fences), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "fence options: the maximum fence angle");
  CHECK_STATUS(partfeed_design_fences(part, "{\"final_edge\": 7}", &fences), PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "the final edge 7 does not exist");
  CHECK_STATUS(partfeed_part_from_file(data_path("parts/seed000_example.json"), "{\"symmetry_tolerance_degrees\": 2}",
                                       &other),
               PARTFEED_INVALID_OPTION);
  CHECK_CONTAINS(partfeed_last_error_message(), "\"symmetry_tolerance_degrees\" must lie in [0, 1)");
  CHECK(fences == NULL && trap == NULL && other == NULL);
  partfeed_part_free(part);
}

static void test_null_arguments(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_part* no_part = NULL;
  partfeed_fence_design* fences = NULL;
  partfeed_trap_design* trap = NULL;
  char* text = NULL;
  CHECK_STATUS(partfeed_part_from_file(NULL, NULL, &no_part), PARTFEED_INVALID_ARGUMENT);
  CHECK_CONTAINS(partfeed_last_error_message(), "path is NULL");
  CHECK_STATUS(partfeed_part_from_file(data_path("parts/seed000_example.json"), NULL, NULL), PARTFEED_INVALID_ARGUMENT);
  CHECK_CONTAINS(partfeed_last_error_message(), "out is NULL");
  CHECK_STATUS(partfeed_part_from_text(NULL, NULL, NULL, &no_part), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_part_from_text(bow_tie, NULL, NULL, NULL), PARTFEED_INVALID_ARGUMENT);
  CHECK(no_part == NULL);
  CHECK_STATUS(partfeed_part_warnings_json(NULL, &text), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_part_warnings_json(part, NULL), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_part_analysis_json(NULL, &text), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_part_analysis_json(part, NULL), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_design_fences(NULL, NULL, &fences), PARTFEED_INVALID_ARGUMENT);
  CHECK_CONTAINS(partfeed_last_error_message(), "part is NULL");
  CHECK_STATUS(partfeed_design_fences(part, NULL, NULL), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_fence_design_json(NULL, &text), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_fence_design_text(NULL, &text), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_fence_design_svg(NULL, NULL, &text), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_design_guillotine_trap(NULL, NULL, &trap), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_design_guillotine_trap(part, NULL, NULL), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_trap_design_json(NULL, &text), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_trap_design_text(NULL, &text), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_trap_design_svg(NULL, NULL, &text), PARTFEED_INVALID_ARGUMENT);
  CHECK(fences == NULL && trap == NULL && text == NULL);
  /* With a design, NULL outputs. */
  CHECK_STATUS(partfeed_design_fences(part, NULL, &fences), PARTFEED_OK);
  CHECK_STATUS(partfeed_fence_design_json(fences, NULL), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_fence_design_text(fences, NULL), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_fence_design_svg(fences, NULL, NULL), PARTFEED_INVALID_ARGUMENT);
  partfeed_fence_design_free(fences);
  CHECK_STATUS(partfeed_design_guillotine_trap(part, NULL, &trap), PARTFEED_OK);
  CHECK_STATUS(partfeed_trap_design_json(trap, NULL), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_trap_design_text(trap, NULL), PARTFEED_INVALID_ARGUMENT);
  CHECK_STATUS(partfeed_trap_design_svg(trap, NULL, NULL), PARTFEED_INVALID_ARGUMENT);
  partfeed_trap_design_free(trap);
  partfeed_part_free(part);
}

static void test_free_null(void) {
  partfeed_string_free(NULL);
  partfeed_part_free(NULL);
  partfeed_fence_design_free(NULL);
  partfeed_trap_design_free(NULL);
}

static void test_last_error(void) {
  partfeed_part* part = NULL;
  char* json = NULL;
  CHECK(partfeed_last_error_message() != NULL);
  CHECK(strcmp(partfeed_last_error_message(), "") == 0); /* before any call */
  CHECK_STATUS(partfeed_part_from_text(bow_tie, NULL, NULL, &part), PARTFEED_INVALID_PART);
  CHECK(strlen(partfeed_last_error_message()) > 0);
  /* The version does not count as a call that succeeds or fails. */
  (void)partfeed_version_string();
  CHECK(strlen(partfeed_last_error_message()) > 0);
  part = load("parts/triangle.json");
  CHECK(strcmp(partfeed_last_error_message(), "") == 0);
  CHECK_STATUS(partfeed_part_analysis_json(NULL, &json), PARTFEED_INVALID_ARGUMENT);
  CHECK(strlen(partfeed_last_error_message()) > 0);
  CHECK_STATUS(partfeed_part_analysis_json(part, &json), PARTFEED_OK);
  CHECK(strcmp(partfeed_last_error_message(), "") == 0);
  partfeed_string_free(json);
  partfeed_part_free(part);
}

/* Hosts with garbage collectors free handles in any order. */
static void test_part_freed_first(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_fence_design* fences = NULL;
  partfeed_trap_design* trap = NULL;
  char* json = NULL;
  char* svg = NULL;
  CHECK_STATUS(partfeed_design_fences(part, NULL, &fences), PARTFEED_OK);
  CHECK_STATUS(partfeed_design_guillotine_trap(part, NULL, &trap), PARTFEED_OK);
  partfeed_part_free(part);
  CHECK_STATUS(partfeed_fence_design_json(fences, &json), PARTFEED_OK);
  CHECK_CONTAINS(json, "\"part\":\"seed000_example\"");
  partfeed_string_free(json);
  CHECK_STATUS(partfeed_trap_design_svg(trap, NULL, &svg), PARTFEED_OK);
  CHECK(svg != NULL && strncmp(svg, "<svg", 4) == 0);
  partfeed_string_free(svg);
  partfeed_fence_design_free(fences);
  partfeed_trap_design_free(trap);
}

/* Const handles may be used from several threads at once; the first trap
 * design builds the part's safe function, so both threads race for it. */
struct trap_work {
  const partfeed_part* part;
  partfeed_status status;
  int message_empty;
  char* json;
};

static void* design_trap_on_thread(void* argument) {
  struct trap_work* work = (struct trap_work*)argument;
  partfeed_trap_design* design = NULL;
  work->status = partfeed_design_guillotine_trap(work->part, NULL, &design);
  work->message_empty = strcmp(partfeed_last_error_message(), "") == 0;
  if (partfeed_trap_design_json(design, &work->json) != PARTFEED_OK) work->json = NULL;
  partfeed_trap_design_free(design);
  return NULL;
}

static void test_threads(void) {
  partfeed_part* part = load("parts/seed000_example.json");
  partfeed_part* bad = NULL;
  struct trap_work work[2];
  pthread_t threads[2];
  int i = 0;
  memset(work, 0, sizeof work);
  /* An error on this thread stays this thread's while the others succeed. */
  CHECK_STATUS(partfeed_part_from_text(bow_tie, "bowtie.json", NULL, &bad), PARTFEED_INVALID_PART);
  for (i = 0; i < 2; ++i) {
    work[i].part = part;
    CHECK(pthread_create(&threads[i], NULL, design_trap_on_thread, &work[i]) == 0);
  }
  for (i = 0; i < 2; ++i) CHECK(pthread_join(threads[i], NULL) == 0);
  CHECK_CONTAINS(partfeed_last_error_message(), "bowtie.json");
  for (i = 0; i < 2; ++i) {
    CHECK_STATUS(work[i].status, PARTFEED_OK);
    CHECK(work[i].message_empty);
    CHECK_CONTAINS(work[i].json, "\"status\":\"designed\"");
  }
  CHECK(work[0].json && work[1].json && strcmp(work[0].json, work[1].json) == 0);
  partfeed_string_free(work[0].json);
  partfeed_string_free(work[1].json);
  partfeed_part_free(part);
}

/* ---- the tools' output, for compare_with_cli.cmake ---- */

static int print_json(const char* mode, int argc, char** argv) {
  partfeed_part* part = NULL;
  char* json = NULL;
  partfeed_status status = PARTFEED_OK;
  const char* options = argc > 3 ? argv[3] : NULL;
  if (argc < 3) {
    fprintf(stderr, "usage: test_c_api %s PART [OPTIONS_JSON]\n", mode);
    return 2;
  }
  status = partfeed_part_from_file(argv[2], NULL, &part);
  if (status == PARTFEED_OK) {
    if (strcmp(mode, "print_fence_json") == 0) {
      partfeed_fence_design* design = NULL;
      status = partfeed_design_fences(part, options, &design);
      if (design && partfeed_fence_design_json(design, &json) != PARTFEED_OK) status = PARTFEED_INTERNAL_ERROR;
      partfeed_fence_design_free(design);
    } else if (strcmp(mode, "print_trap_json") == 0) {
      partfeed_trap_design* design = NULL;
      status = partfeed_design_guillotine_trap(part, options, &design);
      if (design && partfeed_trap_design_json(design, &json) != PARTFEED_OK) status = PARTFEED_INTERNAL_ERROR;
      partfeed_trap_design_free(design);
    } else if (strcmp(mode, "print_analysis_json") == 0) {
      status = partfeed_part_analysis_json(part, &json);
    } else {
      fprintf(stderr, "test_c_api: no mode named %s\n", mode);
      status = PARTFEED_INVALID_ARGUMENT;
    }
  }
  partfeed_part_free(part);
  if (json) printf("%s\n", json);
  partfeed_string_free(json);
  if (status != PARTFEED_OK && status != PARTFEED_NO_DESIGN) {
    fprintf(stderr, "test_c_api: %s: %s\n", partfeed_status_name(status), partfeed_last_error_message());
    return 2;
  }
  return (int)status;
}

struct test_case {
  const char* name;
  void (*run)(void);
};

static const struct test_case cases[] = {
    {"version", test_version},
    {"status_names", test_status_names},
    {"fence_seed", test_fence_seed},
    {"fence_options", test_fence_options},
    {"fence_no_design", test_fence_no_design},
    {"fence_limit_exceeded", test_fence_limit_exceeded},
    {"fence_svg", test_fence_svg},
    {"trap_seed", test_trap_seed},
    {"trap_no_trap", test_trap_no_trap},
    {"analysis", test_analysis},
    {"part_from_text", test_part_from_text},
    {"warnings", test_warnings},
    {"invalid_part", test_invalid_part},
    {"parse_error", test_parse_error},
    {"missing_file", test_missing_file},
    {"limit_exceeded", test_limit_exceeded},
    {"unknown_option", test_unknown_option},
    {"wrong_option_type", test_wrong_option_type},
    {"malformed_options", test_malformed_options},
    {"option_out_of_range", test_option_out_of_range},
    {"null_arguments", test_null_arguments},
    {"free_null", test_free_null},
    {"last_error", test_last_error},
    {"part_freed_first", test_part_freed_first},
    {"threads", test_threads},
};

int main(int argc, char** argv) {
  size_t i = 0;
  if (argc >= 2 && strncmp(argv[1], "print_", 6) == 0) return print_json(argv[1], argc, argv);
  if (argc != 2) {
    fprintf(stderr, "usage: test_c_api CASE\ncases:");
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) fprintf(stderr, " %s", cases[i].name);
    fprintf(stderr, "\n");
    return 2;
  }
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    if (strcmp(argv[1], cases[i].name) == 0) {
      cases[i].run();
      if (failures > 0) {
        fprintf(stderr, "%s: %d check(s) failed\n", argv[1], failures);
        return 1;
      }
      return 0;
    }
  }
  fprintf(stderr, "test_c_api: no case named %s\n", argv[1]);
  return 2;
}
