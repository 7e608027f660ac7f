/* Hyperelastic constants from incompressible uniaxial tension data
 * (the paper's §3.4: Mooney-Rivlin fitted to a stress-stretch curve, with R²),
 * and Debye terms from a dielectric spectrum (the end of this header).
 *
 * Uniaxial tension of an incompressible isotropic solid has the principal
 * stretches λ1 = λ, λ2 = λ3 = λ^(-1/2), hence
 *   I1 = λ² + 2/λ,   I2 = 2λ + 1/λ²,
 * and the nominal (engineering: force per undeformed area) stress is
 *   P(λ) = 2 (λ - λ⁻²) (W1 + W2/λ),   W1 = ∂W/∂I1, W2 = ∂W/∂I2,
 * with W(I1, I2) the energies of material/material.h (hfdea_wiso_eval).
 *
 * Three models are linear in their constants, P = Σ_k c_k φ_k(λ) with
 * g = λ - λ⁻² and x = I1 - 3:
 *   neo-hookean    {mu}             φ = g
 *   mooney-rivlin  {C10, C01}       φ = 2g, 2g/λ
 *   yeoh           {C10, C20, C30}  φ = 2g, 4g x, 6g x²
 * and are solved exactly in the least-squares sense: the n x k design matrix
 * (stresses scaled by their RMS, columns scaled to unit norm) is factorized
 * by Householder QR -- no normal equations, so the error grows with the
 * condition number, not its square.
 *
 * Gent {mu, Jm}: P = mu g / (1 - x/Jm) is linear in mu for a fixed
 * t = 1/Jm.  The best mu(t) is eliminated (variable projection) and the
 * reduced sum of squares SS(t) is scanned over the admissible interval
 * 0 <= t < 1/max(x) (the chains must not lock at any data point; t = 0 is
 * neo-Hookean); the stationary point dSS/dt = 0 inside the best bracket is
 * then bisected to machine precision.  Data without strain stiffening (best
 * fit at Jm -> infinity) or whose best fit locks at the largest stretch are
 * reported as errors that say so.  Arruda-Boyce {mu, locking_stretch}:
 * P = 2 g W1 with W1 = (mu/2) R(y)/R(y0) (mu the initial shear modulus,
 * y = √(I1/3)/locking_stretch), the same search over 1/locking_stretch
 * (fit_locking.c).
 *
 * Ogden {mu_p, alpha_p}, 1 to 3 terms: P = Σ (2 mu_p/alpha_p)(λ^(alpha_p−1)
 * − λ^(−alpha_p/2−1)), linear in the mu_p, which are eliminated (variable
 * projection); a grid of exponent combinations starts Levenberg-Marquardt on
 * the exponents (fit_ogden.c).
 *
 * Units: stretch is dimensionless, stresses and moduli are in Pa, Jm is
 * dimensionless.  Errors: every failure returns a negative hfdea_status with a
 * message (HFDEA_ERROR) naming the data file and line when known.
 * Thread safety: reentrant (no shared state besides the error trace).
 */
#ifndef HFDEA_FIT_H
#define HFDEA_FIT_H

#include "hfdea/scenario.h"

enum {
  /* columns of the largest linear least-squares problem: Ogden's constants,
   * or ε∞ and the Δε of the most Debye terms */
  HFDEA_FIT_MAX_PARAMS = 2 * HFDEA_MAX_OGDEN_TERMS > HFDEA_MAX_DEBYE_TERMS + 1
                             ? 2 * HFDEA_MAX_OGDEN_TERMS
                             : HFDEA_MAX_DEBYE_TERMS + 1,
  HFDEA_FIT_OGDEN_DEFAULT_TERMS = 2, /* terms of an Ogden fit unless told otherwise */
  HFDEA_FIT_COLUMN_LEN = 64    /* stored header names                     */
};

/* Uniaxial data points.  Filled by hfdea_uniaxial_read (which owns the
 * arrays: release them with hfdea_uniaxial_free), or by the caller with its
 * own arrays (then `line` and `source` may be NULL and nothing is freed). */
typedef struct hfdea_uniaxial_data {
  int n;              /* number of points                                  */
  double *stretch;    /* λ (> 0)                                           */
  double *stress;     /* nominal stress P, Pa                              */
  int *line;          /* 1-based line of each point in `source`, or NULL   */
  int header_line;    /* line of the header row (0: not from a file)       */
  char *source;       /* file name for messages, or NULL                   */
  char stretch_column[HFDEA_FIT_COLUMN_LEN]; /* header names that were used */
  char stress_column[HFDEA_FIT_COLUMN_LEN];
} hfdea_uniaxial_data;

/* One fit. */
typedef struct hfdea_fit_result {
  hfdea_hyperelastic h;  /* model and fitted constants (the others 0)      */
  int n_params;          /* constants fitted                               */
  int n_points;          /* points used                                    */
  double r_squared;      /* 1 - SS_res / SS_tot                            */
  double rms_residual;   /* sqrt(SS_res / n), Pa                           */
  double max_residual;   /* max |P_i - P(λ_i)|, Pa                         */
} hfdea_fit_result;

/* Read uniaxial data from a CSV file (the shared data reader,
 * src/output/csv_read.h: comments, blank lines, CRLF, a BOM, quotes).
 *   path  in   file name
 *   d     out  the points (hfdea_uniaxial_free); zeroed on error
 * The header names the columns with their units; columns named like none of
 * these are ignored:
 *   stretch                      λ
 *   strain, strain_pct, strain_% λ - 1 (engineering strain)
 *   nominal_stress_<unit>        nominal stress, any pressure unit (Pa, kPa,
 *   stress_<unit>                MPa, GPa); stress_ is the same
 *   true_stress_<unit>           Cauchy stress σ; P = σ/λ (incompressible)
 * (stretch before strain, then the first stress in this order).
 * Returns HFDEA_OK; HFDEA_ERR_IO if unreadable; HFDEA_ERR_INPUT, with
 * "file:line:column: ..." in the message, for a bad header (a stress without
 * a unit, an unknown unit), no stretch or stress column, a missing or
 * non-numeric cell, or a stretch <= 0; HFDEA_ERR_MEMORY. */
int hfdea_uniaxial_read(const char *path, hfdea_uniaxial_data *d);

/* Free what hfdea_uniaxial_read allocated and zero `d` (NULL-safe). */
void hfdea_uniaxial_free(hfdea_uniaxial_data *d);

/* Fit one model to the data (ogden: HFDEA_FIT_OGDEN_DEFAULT_TERMS terms).
 *   d      in   points (n >= number of constants; stretches > 0)
 *   model  in   which W
 *   out    out  constants and statistics; zeroed on error
 * Returns HFDEA_OK; HFDEA_ERR_INPUT when the data cannot determine the model
 * (too few points, too few distinct stretches away from λ = 1, equal
 * stresses everywhere, a stretch <= 0, Gent or Arruda-Boyce data without
 * strain stiffening or locking at the largest stretch, their mu <= 0);
 * HFDEA_ERR_SOLVER if
 * the Gent or Arruda-Boyce search cannot bracket its optimum, or no Ogden
 * exponents can be fitted; HFDEA_ERR_MEMORY.
 * Constants of the linear models and of Ogden are not constrained in sign: a
 * negative C01, C30 or mu_p is reported as fitted. */
int hfdea_fit_uniaxial(const hfdea_uniaxial_data *d, hfdea_hyper_model model,
                       hfdea_fit_result *out);

/* As hfdea_fit_uniaxial, with n_terms (1..HFDEA_MAX_OGDEN_TERMS) Ogden terms
 * (ignored by the other models; out of range: HFDEA_ERR_INPUT). */
int hfdea_fit_uniaxial_terms(const hfdea_uniaxial_data *d, hfdea_hyper_model model, int n_terms,
                             hfdea_fit_result *out);

/* Nominal uniaxial stress of a model, through hfdea_wiso_eval (ogden: its
 * principal tensions).
 *   h        in   model and constants (Pa)
 *   stretch  in   λ > 0
 *   P        out  nominal stress, Pa
 * Returns HFDEA_OK; HFDEA_ERR_INPUT for λ <= 0; HFDEA_RECOVERABLE_INVERTED
 * (> 0) when a Gent material is locked at λ. */
int hfdea_uniaxial_stress(const hfdea_hyperelastic *h, double stretch, double *P);

/* Number of constants of `model` (1, 2, 3, 2, 2; ogden 2 per term, of
 * HFDEA_FIT_OGDEN_DEFAULT_TERMS terms). */
int hfdea_fit_n_params(hfdea_hyper_model model);

/* Model from its scenario name ("neo-hookean", "mooney-rivlin", "yeoh",
 * "gent", "arruda-boyce", "ogden").  Returns HFDEA_OK or HFDEA_ERR_INPUT (no message recorded). */
int hfdea_fit_model_parse(const char *name, hfdea_hyper_model *model);

/* ---- Debye terms from a dielectric spectrum (fit_debye.c) ------------------ */

/* A spectrum: the relative permittivity ε* = ε' − iε'' at n frequencies.
 * Filled by hfdea_dielectric_read (release with hfdea_dielectric_free) or by
 * the caller with its own arrays (line and source may be NULL). */
typedef struct hfdea_dielectric_data {
  int n;
  double *frequency;   /* Hz (> 0)                                 */
  double *eps_real;    /* ε'                                       */
  double *eps_imag;    /* ε'' (the loss, >= 0 for a passive wall)  */
  int *line;           /* 1-based line of each point, or NULL      */
  int header_line;
  char *source;        /* file name for messages, or NULL          */
} hfdea_dielectric_data;

/* A fit: ε*(ω) = ε∞ + Σ Δε_k/(1 + iωτ_k), the terms by increasing τ. */
typedef struct hfdea_debye_fit {
  double eps_inf;                                /* ε∞ (relative)              */
  int n_terms;
  hfdea_debye_term term[HFDEA_MAX_DEBYE_TERMS];  /* Δε_k, τ_k (s)              */
  int n_points;
  double r_squared;      /* 1 − SS_res/SS_tot over ε' and ε'' together        */
  double rms_residual;   /* √(SS_res / 2n)                                     */
  double max_residual;   /* max |fit − data| of either part                   */
} hfdea_debye_fit;

/* Read a spectrum through the shared data reader (output/csv_read.h):
 * columns frequency_<unit>, permittivity_real, permittivity_imag, no other.
 * Returns HFDEA_OK; HFDEA_ERR_IO; HFDEA_ERR_INPUT with "file:line:col:
 * column ...: what (found ...; expected ...)" for a bad file, a missing
 * column or a frequency <= 0; HFDEA_ERR_MEMORY. */
int hfdea_dielectric_read(const char *path, hfdea_dielectric_data *d);

/* Free what hfdea_dielectric_read allocated and zero d (NULL-safe). */
void hfdea_dielectric_free(hfdea_dielectric_data *d);

/* Fit n_terms (1..HFDEA_MAX_DEBYE_TERMS) Debye terms to the spectrum.
 *   out  out  the fit; zeroed on error
 * Returns HFDEA_OK; HFDEA_ERR_INPUT when the data cannot determine the terms
 * (fewer distinct frequencies than n_terms + 1, all zero); HFDEA_ERR_SOLVER
 * if no fit is found; HFDEA_ERR_MEMORY.  The amplitudes are not constrained:
 * a Δε <= 0 or an ε∞ < 1 is reported as fitted (the caller says what a
 * scenario would refuse). */
int hfdea_fit_debye(const hfdea_dielectric_data *d, int n_terms, hfdea_debye_fit *out);

/* The fitted model at one frequency (Hz): ε' and ε''. */
void hfdea_debye_spectrum(const hfdea_debye_fit *fit, double frequency, double *eps_real,
                          double *eps_imag);

#endif /* HFDEA_FIT_H */
