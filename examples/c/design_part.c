/* design_part: fences and a guillotine trap for one part file, printed as
 * the JSON the command-line tools print. The C interface in one page:
 * handles in, JSON out, a status code and a message on failure. */

#include <stdio.h>

#include "partfeed/partfeed.h"

static int report(const char* what, partfeed_status status) {
  fprintf(stderr, "design_part: %s: %s: %s\n", what, partfeed_status_name(status), partfeed_last_error_message());
  return 2;
}

int main(int argc, char** argv) {
  partfeed_part* part = NULL;
  partfeed_fence_design* fences = NULL;
  partfeed_trap_design* trap = NULL;
  char* json = NULL;
  partfeed_status status;

  if (argc != 2) {
    fprintf(stderr, "usage: design_part PART_FILE\n");
    return 2;
  }
  printf("partfeed %s\n", partfeed_version_string());

  status = partfeed_part_from_file(argv[1], NULL, &part);
  if (status != PARTFEED_OK) return report("reading the part", status);

  /* PARTFEED_NO_DESIGN is a result, not an error: the JSON says why. */
  status = partfeed_design_fences(part, "{\"max_fence_angle_degrees\": 60}", &fences);
  if (status != PARTFEED_OK && status != PARTFEED_NO_DESIGN) {
    partfeed_part_free(part);
    return report("designing fences", status);
  }
  if (partfeed_fence_design_json(fences, &json) == PARTFEED_OK) printf("fences (%s): %s\n", partfeed_status_name(status), json);
  partfeed_string_free(json);
  partfeed_fence_design_free(fences);

  status = partfeed_design_guillotine_trap(part, NULL, &trap);
  partfeed_part_free(part); /* the design keeps what it needs of the part */
  if (status != PARTFEED_OK && status != PARTFEED_NO_DESIGN) return report("designing a trap", status);
  if (partfeed_trap_design_json(trap, &json) == PARTFEED_OK) printf("trap (%s): %s\n", partfeed_status_name(status), json);
  partfeed_string_free(json);
  partfeed_trap_design_free(trap);
  return 0;
}
