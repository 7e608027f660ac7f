/* The pixels of a plot (src/output/plot.c, plot_png.c): PLplot's memcairo
 * device, which the plots draw with, gives the very pixels its pngcairo
 * device gave before, and the PNG writer keeps them exactly.
 *
 * - memcairo = pngcairo: the same page (axes, labels with UTF-8 text, an
 *   antialiased curve of 20 000 points, a translucent band, a filled
 *   polygon) drawn by both devices; pngcairo's file is decoded and compared
 *   pixel by pixel with memcairo's memory, started white as plot.c starts
 *   it.  Not one pixel may differ.
 * - The writer is lossless: random pixels and flat areas written with
 *   hfdea_pl_png_write and decoded again (libpng) are the same bytes.
 * - A plot drawn through the library has a white background, the palette's
 *   blue (31, 119, 180) on its curve and red and blue in the right channels
 *   (a swap of R and B would give (180, 119, 31)). */
#include <math.h>
#include <plplot.h>
#include <png.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "hfdea/status.h"
#include "output/plot.h"
#include "output/plot_impl.h"
#include "workdir.h"

enum { WIDTH = 640, HEIGHT = 480, CURVE_POINTS = 20000, RGB = 3, WHITE = 255 };
enum { BAND_ALPHA_PERCENT = 35 };
static const double PI = 3.14159265358979323846;

/* Decode a PNG to RGB (w x h x 3, malloc'ed), or NULL. */
static unsigned char *decode(const char *path, int *w, int *h) {
  png_image im;
  memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&im, path)) return NULL;
  im.format = PNG_FORMAT_RGB;
  unsigned char *buf = malloc(PNG_IMAGE_SIZE(im));
  if (!buf || !png_image_finish_read(&im, NULL, buf, 0, NULL)) {
    free(buf);
    png_image_free(&im);
    return NULL;
  }
  *w = (int)im.width;
  *h = (int)im.height;
  return buf;
}

/* One page of what the plots draw, into the current stream. */
static void draw_page(void) {
  static double x[CURVE_POINTS], y[CURVE_POINTS];
  for (int i = 0; i < CURVE_POINTS; i++) {
    x[i] = 45.0 * i / (CURVE_POINTS - 1);
    y[i] = sin(2.0 * PI * x[i] / 7.0) * exp(-x[i] / 30.0) + 0.01 * sin(3.1 * i);
  }
  plscol0a(3, 31, 119, 180, 1.0);
  plscol0a(4, 255, 127, 14, BAND_ALPHA_PERCENT / 100.0);
  pladv(0);
  plvpor(0.12, 0.95, 0.12, 0.9);
  plwind(0.0, 45.0, -1.2, 1.2);
  plcol0(1);
  plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
  pllab("time (s)", "strain (%)", "fiber I: 5 µm, 20 °C, 10³ V");
  double bx[4] = {5.0, 25.0, 25.0, 5.0}, by[4] = {-0.5, -0.5, 0.5, 0.5};
  plcol0(4);
  plfill(4, bx, by);
  plcol0(3);
  plwidth(2.0);
  plline(CURVE_POINTS, x, y);
  plptex(30.0, 0.9, 1.0, 0.2, 0.0, "rotated label ε₀");
}

static void memcairo_equals_pngcairo(void) {
  PLINT previous = 0, stream = -1;
  plgstrm(&previous);
  plmkstrm(&stream);
  plsdev("pngcairo");
  plsfnam("pngcairo.png");
  plspage(0.0, 0.0, WIDTH, HEIGHT, 0, 0);
  plscolbg(WHITE, WHITE, WHITE); /* pngcairo paints it; memcairo's memory starts so */
  plinit();
  draw_page();
  plend1();
  unsigned char *mem = malloc((size_t)WIDTH * HEIGHT * RGB);
  CHECK(mem != NULL);
  if (!mem) return;
  memset(mem, WHITE, (size_t)WIDTH * HEIGHT * RGB);
  plmkstrm(&stream);
  plsdev("memcairo");
  plsmem(WIDTH, HEIGHT, mem);
  plscolbg(WHITE, WHITE, WHITE);
  plinit();
  draw_page();
  plend1();
  plsstrm(previous);
  int w = 0, h = 0;
  unsigned char *file = decode("pngcairo.png", &w, &h);
  CHECK(file && w == WIDTH && h == HEIGHT);
  long differ = 0, coloured = 0;
  for (size_t i = 0; file && i < (size_t)WIDTH * HEIGHT; i++) {
    differ += memcmp(file + RGB * i, mem + RGB * i, RGB) != 0;
    coloured += mem[RGB * i] != mem[RGB * i + 2];
  }
  CHECKF(differ == 0, "%ld of %d pixels differ", differ, WIDTH * HEIGHT);
  CHECK(coloured > WIDTH); /* the curve and the band were drawn */
  free(file);
  free(mem);
}

static void writer_is_lossless(void) {
  enum { W = 301, H = 97 }; /* odd sizes: no row is a multiple of anything */
  unsigned char *px = malloc((size_t)W * H * RGB);
  CHECK(px != NULL);
  if (!px) return;
  uint32_t state = 12345u;
  for (size_t i = 0; i < (size_t)W * H * RGB; i++) {
    state = state * 1664525u + 1013904223u;
    px[i] = i < (size_t)W * RGB * (H / 2) ? (unsigned char)(state >> 24) : (unsigned char)(i % 7);
  }
  CHECK(hfdea_pl_png_write("lossless.png", px, W, H) == HFDEA_OK);
  int w = 0, h = 0;
  unsigned char *back = decode("lossless.png", &w, &h);
  CHECK(back && w == W && h == H && memcmp(back, px, (size_t)W * H * RGB) == 0);
  /* an unwritable path: an error, not a crash */
  CHECK(hfdea_pl_png_write("no-such-dir/x.png", px, W, H) == HFDEA_ERR_IO);
  hfdea_error_clear();
  free(back);
  free(px);
}

static void library_plot_colours(void) {
  enum { N = 200 };
  double x[N], y[N];
  for (int i = 0; i < N; i++) {
    x[i] = i;
    y[i] = sin(i * 0.05);
  }
  hfdea_plot_series s = {.n = N, .x = x, .y = y, .label = "curve",
                         .color = HFDEA_PLOT_COLOR_BLUE};
  hfdea_plot_spec sp = {.title = "colours", .x_label = "x", .y_label = "y", .series = &s,
                        .n_series = 1, .width = WIDTH, .height = HEIGHT};
  CHECK(hfdea_plot_lines(&sp, "library.png") == HFDEA_OK);
  int w = 0, h = 0;
  unsigned char *px = decode("library.png", &w, &h);
  CHECK(px && w == WIDTH && h == HEIGHT);
  long blue = 0, swapped = 0;
  for (size_t i = 0; px && i < (size_t)w * h; i++) {
    const unsigned char *p = px + RGB * i;
    blue += p[0] == 31 && p[1] == 119 && p[2] == 180;
    swapped += p[0] == 180 && p[1] == 119 && p[2] == 31;
  }
  CHECK(px && px[0] == WHITE && px[1] == WHITE && px[2] == WHITE); /* top left corner */
  CHECK(px && px[RGB * ((size_t)w * h - 1)] == WHITE);              /* bottom right */
  CHECKF(blue > N && swapped == 0, "%ld blue pixels, %ld with red and blue swapped", blue,
         swapped);
  free(px);
}

int main(int argc, char **argv) {
  test_enter_workdir(&argc, argv);
  memcairo_equals_pngcairo();
  writer_is_lossless();
  library_plot_colours();
  CHECK_DONE();
}
