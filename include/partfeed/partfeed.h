#pragma once
/* The C interface of partfeed: what plugins in C#, Python (ctypes) or any
 * other host that can call C use. It is a thin layer over the C++ library:
 *
 * - Opaque handles (partfeed_part, partfeed_fence_design,
 *   partfeed_trap_design), each created by one function and freed by its
 *   *_free function.
 * - JSON strings in and out. Results are exactly the JSON the command-line
 *   tools print with --format json (one line, no trailing newline); their
 *   keys, units and frames are documented with the C++ functions that write
 *   them (partfeed/analysis_report.h, fence_report.h, trap_report.h) and in
 *   docs/USER_GUIDE.md: fences in the belt frame of MODEL.md section 3,
 *   traps in the track frame of section 4, lengths in the part file's units,
 *   angles in degrees. Options are JSON objects whose keys are the fields of
 *   the C++ option structs (see each function).
 * - Every function returns a partfeed_status; none lets an exception or a
 *   longjmp cross the boundary. When a call fails, partfeed_last_error_message
 *   says why on the calling thread.
 *
 * Conventions for every function below:
 * - A `T** out` argument must not be NULL. It is set to NULL first and
 *   filled only when the function returns PARTFEED_OK (or, where stated,
 *   PARTFEED_NO_DESIGN): on failure *out is NULL and nothing needs freeing.
 * - Strings returned through `char**` are NUL-terminated UTF-8, allocated
 *   by the library and owned by the caller, who frees them with
 *   partfeed_string_free (not free(): the host may use another C runtime).
 * - Strings passed in are NUL-terminated UTF-8 and only read during the call;
 *   the library keeps no pointer to them.
 * - An options argument may be NULL or "{}" for the defaults. An unknown key,
 *   a key given twice, a value of the wrong type, null, or text that is not
 *   a JSON object gives PARTFEED_INVALID_OPTION with a message naming the
 *   key; so does a value out of range.
 * - A NULL where a handle or string is required gives
 *   PARTFEED_INVALID_ARGUMENT.
 * - Any call may also return PARTFEED_OUT_OF_MEMORY or
 *   PARTFEED_INTERNAL_ERROR (a bug in partfeed: please report the message).
 *
 * Threads: the library holds no global state except the last error message,
 * which is per thread. Handles are immutable once made: the functions taking
 * `const` handles may be called on the same handle from several threads at
 * once (the part's safe function, built on first use by a trap design, is
 * built once under a lock). Freeing a handle must not race with any other
 * use of it. */

#include <stddef.h>

#include "partfeed/export.h"
#include "partfeed/version.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What a call did. The values are fixed (they are part of the ABI); 0 and 1
 * are the command-line tools' exit statuses for "designed" and "no design
 * exists". */
typedef enum partfeed_status {
  PARTFEED_OK = 0,
  /* Not an error: the design functions' result when no design exists; the
   * design handle is filled and its JSON says why. */
  PARTFEED_NO_DESIGN = 1,
  /* A part file or text could not be read: missing, unreadable, malformed.
   * The message names the file (or source name) and where. */
  PARTFEED_PARSE_ERROR = 2,
  /* The outline or center of mass cannot describe a part; the message names
   * the vertices or edges by their 0-based input index. */
  PARTFEED_INVALID_PART = 3,
  /* An options JSON is malformed, has an unknown key or a wrong type, or a
   * value is out of range or contradicts another. */
  PARTFEED_INVALID_OPTION = 4,
  /* Valid input beyond a documented limit (docs/FORMATS.md "Limits"; the
   * fence search's max_fences and max_states). */
  PARTFEED_LIMIT_EXCEEDED = 5,
  /* The call itself is wrong: a NULL pointer, or a request the handle cannot
   * serve (drawing a design that does not exist). */
  PARTFEED_INVALID_ARGUMENT = 6,
  PARTFEED_OUT_OF_MEMORY = 7,
  PARTFEED_INTERNAL_ERROR = 8
} partfeed_status;

/* The status's name in lower case ("ok", "no_design", "parse_error", ...),
 * "unknown" for a value that is none of them. A static string: do not free. */
PARTFEED_API const char* partfeed_status_name(partfeed_status status);

/* The message of the last call on this thread that failed (returned neither
 * PARTFEED_OK nor PARTFEED_NO_DESIGN); "" once a later call succeeds, and
 * before any call. Never NULL. Owned by the library and valid until the next
 * partfeed call on this thread: copy it to keep it. */
PARTFEED_API const char* partfeed_last_error_message(void);

/* The version of the library linked, "MAJOR.MINOR.PATCH". It can differ from
 * PARTFEED_VERSION_STRING (the headers compiled against) when a program runs
 * against another build of the shared library. A static string: do not free.
 * Does not touch the last error message. */
PARTFEED_API const char* partfeed_version_string(void);

/* Frees a string returned by the library. NULL is a no-op. */
PARTFEED_API void partfeed_string_free(char* text);

/* ---- Parts ---------------------------------------------------------------
 * A part: its outline, its center of mass, and its push function (stable
 * orientations, numbered 1, 2, ... by increasing angle of their contact
 * normal, as the JSON reports them), computed when the part is made.
 *
 * Part options (NULL or "{}" for the defaults):
 *   symmetry_tolerance_degrees  number in [0, 1), default 0.01: degrees within
 *                               which the push function counts as symmetric
 *                               (the tools' --symmetry-tolerance). */
typedef struct partfeed_part partfeed_part;

/* Reads a part file: JSON or WKT POLYGON, told apart by the text, as the
 * tools read them (docs/FORMATS.md). Messages start with `path`.
 * Returns PARTFEED_OK, PARSE_ERROR (missing, unreadable or malformed file),
 * INVALID_PART, LIMIT_EXCEEDED, INVALID_OPTION, INVALID_ARGUMENT (path or
 * out NULL). Free *out with partfeed_part_free. */
PARTFEED_API partfeed_status partfeed_part_from_file(const char* path, const char* options_json, partfeed_part** out);

/* Reads a part from the text of a part file, JSON or WKT (as
 * partfeed_part_from_file does after reading the file). `source_name` names
 * the text in messages and gives the part's default name (its stem, as for a
 * file name); NULL means "part". Returns as partfeed_part_from_file. */
PARTFEED_API partfeed_status partfeed_part_from_text(const char* text, const char* source_name,
                                                     const char* options_json, partfeed_part** out);

/* Frees a part. NULL is a no-op. Designs made from it stay valid: each keeps
 * what it needs of the part. */
PARTFEED_API void partfeed_part_free(partfeed_part* part);

/* The warnings reading the part gave (such as unknown top-level keys), as a
 * JSON array of strings, each starting with the path or source name; "[]"
 * when there were none. The tools print them on stderr.
 * Returns PARTFEED_OK or INVALID_ARGUMENT. */
PARTFEED_API partfeed_status partfeed_part_warnings_json(const partfeed_part* part, char** json_out);

/* The part analysis (hull, stable orientations with their basins and
 * probabilities, symmetry): what the tools print with --analyze --format
 * json. Returns PARTFEED_OK or INVALID_ARGUMENT. */
PARTFEED_API partfeed_status partfeed_part_analysis_json(const partfeed_part* part, char** json_out);

/* ---- Fence designs -------------------------------------------------------
 * Fence options (NULL or "{}" for the defaults), the fields of the C++
 * Fence_options (partfeed/fence_design.h), with the tools' flags:
 *   min_fence_angle_degrees         number, default 0   (--min-fence-angle)
 *   max_fence_angle_degrees         number, default 90  (--max-fence-angle)
 *   fence_friction                  number, default 0   (--fence-friction)
 *   final_edge                      integer >= 1 or null, default null: the
 *                                   stable orientation that ends against the
 *                                   last fence (--final-edge)
 *   unconstrained                   boolean, default false: a push plan for a
 *                                   robot pusher, no belt (--unconstrained)
 *   tail_lag_degrees                number, default 0   (--tail-lag)
 *   min_tolerance_degrees           number, default 0   (--min-tolerance)
 *   optimisation_precision_degrees  number, default 1e-4
 *   max_fences                      integer, default 0: 2N + 2 for a part
 *                                   with N stable orientations, at least 64,
 *                                   as the fence_design tool (--max-fences)
 *   max_states                      integer, default 20000000 */
typedef struct partfeed_fence_design partfeed_fence_design;

/* The shortest fence design for the part (see design_fences in
 * partfeed/fence_design.h); every design returned has passed the independent
 * verification. Returns PARTFEED_OK (designed), PARTFEED_NO_DESIGN (no design
 * exists under these options: *out is filled all the same, and its JSON says
 * why), INVALID_OPTION, LIMIT_EXCEEDED (the search reached max_fences or
 * max_states), INVALID_ARGUMENT. Free *out with partfeed_fence_design_free. */
PARTFEED_API partfeed_status partfeed_design_fences(const partfeed_part* part, const char* options_json,
                                                    partfeed_fence_design** out);

/* Frees a fence design. NULL is a no-op. */
PARTFEED_API void partfeed_fence_design_free(partfeed_fence_design* design);

/* The design as one line of JSON, byte for byte what `fence_design PART
 * --format json` prints for the same options (without the newline):
 * {"part": ..., "status": "designed" | "no_design", "fences": [...], ...}.
 * Returns PARTFEED_OK or INVALID_ARGUMENT. */
PARTFEED_API partfeed_status partfeed_fence_design_json(const partfeed_fence_design* design, char** json_out);

/* The design as the table the tool prints without --format json.
 * Returns PARTFEED_OK or INVALID_ARGUMENT. */
PARTFEED_API partfeed_status partfeed_fence_design_text(const partfeed_fence_design* design, char** text_out);

/* The design laid out on a belt and drawn to scale, as an SVG document (what
 * `fence_design --svg` writes; see partfeed/fence_drawing.h). Drawing
 * options (NULL or "{}" for the defaults):
 *   belt_width  number, default 0: the belt width in part units; 0 for about
 *               3 part diameters. Otherwise it must exceed the part's
 *               diameter (--belt-width).
 * A belt too narrow for the layout is not an error: the drawing marks the
 * fences that do not fit. Returns PARTFEED_OK, INVALID_OPTION (bad drawing
 * options), INVALID_ARGUMENT (NULL, a design whose status is no_design, or a
 * push plan, which has no belt). */
PARTFEED_API partfeed_status partfeed_fence_design_svg(const partfeed_fence_design* design,
                                                       const char* drawing_options_json, char** svg_out);

/* ---- Guillotine traps ----------------------------------------------------
 * Trap options (NULL or "{}" for the defaults), the fields of the C++
 * Trap_options (partfeed/guillotine_trap.h), with the tools' flags:
 *   orientation             integer >= 0, default 0: the stable orientation
 *                           to feed; 0 for the most probable one that some
 *                           trap can feed (--orientation)
 *   gap_only                boolean, default false: phi = 90 only (--gap)
 *   min_trap_angle_degrees  number in [0, 90), default 10 (--min-trap-angle) */
typedef struct partfeed_trap_design partfeed_trap_design;

/* A guillotine trap for the part (see design_guillotine_trap in
 * partfeed/guillotine_trap.h), confirmed by an independent brute-force
 * sweep. Returns PARTFEED_OK (designed), PARTFEED_NO_DESIGN (no trap exists:
 * *out is filled all the same, and its JSON gives the reason),
 * INVALID_OPTION (including an orientation the part does not have),
 * LIMIT_EXCEEDED (a part more than 10^6 times as long as it is wide, or
 *   reaching beyond 1e150 or within 1e-140 from its center of mass),
 * INVALID_ARGUMENT. Free *out with partfeed_trap_design_free. */
PARTFEED_API partfeed_status partfeed_design_guillotine_trap(const partfeed_part* part, const char* options_json,
                                                             partfeed_trap_design** out);

/* Frees a trap design. NULL is a no-op. */
PARTFEED_API void partfeed_trap_design_free(partfeed_trap_design* design);

/* The design as one line of JSON, byte for byte what `guillotine_trap PART
 * --format json` prints for the same options (without the newline):
 * {"part": ..., "status": "designed" | "no_trap", "preferred": ..., ...}.
 * Returns PARTFEED_OK or INVALID_ARGUMENT. */
PARTFEED_API partfeed_status partfeed_trap_design_json(const partfeed_trap_design* design, char** json_out);

/* The design as the table the tool prints without --format json.
 * Returns PARTFEED_OK or INVALID_ARGUMENT. */
PARTFEED_API partfeed_status partfeed_trap_design_text(const partfeed_trap_design* design, char** text_out);

/* The track with the cut and the part in each stable orientation, and F_safe
 * beside it, as an SVG document (what `guillotine_trap --svg` writes; see
 * partfeed/trap_drawing.h). Drawing options: none yet; NULL or "{}" (any key
 * gives INVALID_OPTION). Returns PARTFEED_OK, INVALID_OPTION,
 * INVALID_ARGUMENT (NULL, or a design whose status is no_trap). */
PARTFEED_API partfeed_status partfeed_trap_design_svg(const partfeed_trap_design* design,
                                                      const char* drawing_options_json, char** svg_out);

#ifdef __cplusplus
}
#endif
