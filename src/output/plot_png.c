/* The PNG file of a plot, written with libpng from the pixels PLplot's
 * memcairo device drew (plot.c).
 *
 * Why not PLplot's pngcairo device: it hands the picture to cairo's
 * cairo_surface_write_to_png_stream, which leaves libpng at its defaults:
 * every row is filtered five ways to pick the best filter, then deflated at
 * zlib level 6.  For the main job's five plots (1200 x 800..1100 pixels) that
 * cost 2.25 G instructions, 5 % of the whole run.  A plot is mostly flat
 * colour with thin lines: unfiltered rows deflate as well as filtered ones
 * and zlib's fast levels find the long runs.  Measured on those five plots
 * (callgrind, instructions in png_write_row + png_write_end; bytes of the five
 * files): the defaults 2.25 G and 409 KB; no filter, level 6: 0.95 G and
 * 369 KB; no filter, level 3: 0.40 G and 449 KB; no filter, level 1: 0.39 G
 * and 467 KB.  The pixels are the same whatever the choice (PNG is
 * lossless); level 3 is taken.
 *
 * libpng reports errors by longjmp to the setjmp below; nothing the jump
 * skips holds a resource (the file is closed after it either way). */
#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hfdea/status.h"
#include "output/plot_impl.h"

/* zlib level (0 none .. 9 best): the fastest that still finds a plot's
 * long runs of one colour (see the top of this file). */
enum { PLOT_PNG_ZLIB_LEVEL = 3 };
enum { PLOT_PNG_BIT_DEPTH = 8, PLOT_PNG_CHANNELS = 3 };

/* libpng's message for the error that follows (longjmp). */
typedef struct png_failure {
  char message[256];
} png_failure;

static void on_png_error(png_structp png, png_const_charp message) {
  png_failure *f = png_get_error_ptr(png);
  snprintf(f->message, sizeof f->message, "%s", message);
  png_longjmp(png, 1);
}

static void on_png_warning(png_structp png, png_const_charp message) {
  (void)png;
  (void)message; /* a warning changes nothing in the file */
}

/* Rows of the image, top first, as png_write_image wants them. */
static int write_rows(png_structp png, png_infop info, png_bytep *rows) {
  if (setjmp(png_jmpbuf(png))) return HFDEA_ERR_IO;
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, info);
  return HFDEA_OK;
}

int hfdea_pl_png_write(const char *path, const unsigned char *rgb, int width, int height) {
  png_bytep *rows = malloc(sizeof *rows * (size_t)height);
  if (!rows) HFDEA_ERROR(HFDEA_ERR_MEMORY, "%s: rows of the plot", path);
  for (int y = 0; y < height; y++)
    rows[y] = (png_bytep)(rgb + (size_t)y * (size_t)width * PLOT_PNG_CHANNELS);
  FILE *f = fopen(path, "wb");
  if (!f) {
    const int err = errno;
    free(rows);
    HFDEA_ERROR(HFDEA_ERR_IO, "%s: cannot write plot: %s", path, strerror(err));
  }
  png_failure failure = {"out of memory"};
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : NULL;
  int rc = info ? HFDEA_OK : HFDEA_ERR_MEMORY;
  if (rc == HFDEA_OK) {
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)width, (png_uint_32)height, PLOT_PNG_BIT_DEPTH,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_set_compression_level(png, PLOT_PNG_ZLIB_LEVEL);
    rc = write_rows(png, info, rows);
  }
  png_destroy_write_struct(png ? &png : NULL, info ? &info : NULL);
  free(rows);
  const int closed = fclose(f) == 0;
  if (rc != HFDEA_OK)
    HFDEA_ERROR(rc, "%s: cannot write plot: %s", path, failure.message);
  if (!closed) HFDEA_ERROR(HFDEA_ERR_IO, "%s: cannot write plot: %s", path, strerror(errno));
  return HFDEA_OK;
}
