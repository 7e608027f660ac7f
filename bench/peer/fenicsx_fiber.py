"""The static staircase of the paper's fiber I in FEniCSx (dolfinx 0.5), the
same problem that hfdea solves (docs/physics.md):

* reference wall [A, B] x [0, L0] in (R, Z), axisymmetric, dV = R dR dZ (2*pi dropped);
* mixed Q2 (u_r, u_z) / Q1 (p) / Q2 (phi) on quadrilaterals, 3 x 3 Gauss points;
* enthalpy Psi = W_MR(C_bar) + p (J - 1) - p^2 / (2 kappa) - eps/2 J C^-1 : (E0 x E0),
  E0 = -Grad phi (reference gradient), Mooney-Rivlin C10, C01;
* phi = V on the inner surface, 0 on the outer one;
* top end Z = L0: u_z = 0 (sliding: u_r free); bottom end Z = 0: a rigid end cap,
  every bottom node shares one vertical displacement w (u_r free), loaded by the
  hanging mass m g; gravity rho g on the wall;
* the loaded 0 V state, then 0 .. 2 kV in 250 V steps, each level's Newton
  starting from the previous level; exact Newton (UFL derivative), LU.

With --held LAMBDA (the issue-16 cases, bench/peer/run_held.sh) the bottom cap
is instead held at the prestretch LAMBDA (every bottom u_z = (1 - LAMBDA) L0,
one Newton solve from the reference state with backtracking, as hfdea's
loaded reference), and the levels run at that length; --ends clamped fixes u_r
at both ends, --coverage C0 C1 grounds the outer surface only for C0 L0 <= Z
<= C1 L0 (hfdea's outer_coverage: the same Q2 nodes), --eps-r and --kappa set
the permittivity and the bulk modulus (in units of mu0).  It then prints the
hold force on the bottom cap at 0 V and at the top level (the sum of the
residual's bottom u_z rows, as hfdea's hold_force_N) and the blocked force.

The rigid cap is a multi-point constraint, which dolfinx 0.5 has no built-in
for: the reduced system is T^T K T, T the 0/1 matrix that maps the free unknowns
and w to all dofs (PETSc MatPtAP, symbolic product reused), so the unknowns are
exactly hfdea's.  Everything is non-dimensional (wall thickness H, shear
modulus mu0, potential H sqrt(mu0/eps)), as in hfdea.

Prints one line per run, `key=value` pairs, for bench/peer/compare.py.
Usage: /usr/bin/python3 fenicsx_fiber.py NR NZ [--lu mumps|klu|superlu|umfpack|petsc]
           [--held LAMBDA [--ends sliding|clamped] [--coverage C0 C1] [--eps-r E] [--kappa K]]
"""
import argparse
import sys
import time

t_import0 = time.perf_counter()
import numpy as np
from mpi4py import MPI
from petsc4py import PETSc
import ufl
from dolfinx import fem, mesh
from dolfinx.fem.petsc import assemble_matrix, assemble_vector, create_matrix, create_vector
t_import = time.perf_counter() - t_import0

# ---- fiber I (scenarios/fiber1-staircase.yaml) -------------------------------
A, B, L0 = 142e-6, 235e-6, 20e-3          # m
C10, C01 = 64.5e3, 17.3e3                 # Pa
KAPPA = 163.6e6                           # Pa
RHO, GRAV, MASS = 1000.0, 9.81, 0.6e-3    # kg/m^3, m/s^2, kg
LEVELS = [250.0 * k for k in range(9)]    # V
FNORM_TOL = 1e-10                         # max-norm of the scaled residual
MAX_NEWTON = 60

ap = argparse.ArgumentParser()
ap.add_argument("nr", type=int)
ap.add_argument("nz", type=int)
ap.add_argument("--lu", default="mumps")
ap.add_argument("--held", type=float, default=0.0)
ap.add_argument("--ends", default="sliding", choices=("sliding", "clamped"))
ap.add_argument("--coverage", type=float, nargs=2, default=(0.0, 1.0))
ap.add_argument("--eps-r", type=float, default=2.8)
ap.add_argument("--kappa", type=float, default=0.0)
args = ap.parse_args()
EPS = args.eps_r * 8.8541878128e-12
if args.kappa > 0.0:
    KAPPA = args.kappa * 2.0 * (C10 + C01)
COVERAGE_TOL = 1e-9                       # relative: hfdea's node selection

t_setup0 = time.perf_counter()
H = B - A
MU0 = 2.0 * (C10 + C01)
V0 = H * np.sqrt(MU0 / EPS)               # potential scale
comm = MPI.COMM_SELF
msh = mesh.create_rectangle(comm, [np.array([A / H, 0.0]), np.array([B / H, L0 / H])],
                            [args.nr, args.nz], cell_type=mesh.CellType.quadrilateral)
cell = msh.ufl_cell()
Ve = ufl.VectorElement("Lagrange", cell, 2)
Pe = ufl.FiniteElement("Lagrange", cell, 1)
Fe = ufl.FiniteElement("Lagrange", cell, 2)
W = fem.FunctionSpace(msh, ufl.MixedElement([Ve, Pe, Fe]))
sol = fem.Function(W)
u, p, phi = ufl.split(sol)

X = ufl.SpatialCoordinate(msh)
R = X[0]
G = ufl.grad(u)
F = ufl.as_matrix([[1 + G[0, 0], G[0, 1], 0], [G[1, 0], 1 + G[1, 1], 0], [0, 0, 1 + u[0] / R]])
J = (F[0, 0] * F[1, 1] - F[0, 1] * F[1, 0]) * F[2, 2]
C = F.T * F
I1 = ufl.tr(C)
I2 = 0.5 * (I1 * I1 - ufl.tr(C * C))
Jm23 = J ** (-2.0 / 3.0)
c10, c01, kap = C10 / MU0, C01 / MU0, KAPPA / MU0
W_iso = c10 * (Jm23 * I1 - 3) + c01 * (Jm23 * Jm23 * I2 - 3)
E0 = ufl.as_vector([-phi.dx(0), -phi.dx(1), 0])
Psi = W_iso + p * (J - 1) - p * p / (2 * kap) - 0.5 * J * ufl.dot(E0, ufl.inv(C) * E0)
rho_g = RHO * GRAV * H / MU0              # weight of the wall per volume
dx = ufl.Measure("dx", domain=msh, metadata={"quadrature_degree": 4})  # 3 x 3 Gauss
Pi = (Psi + rho_g * u[1]) * R * dx
res_form = ufl.derivative(Pi, sol, ufl.TestFunction(W))
jac_form = ufl.derivative(res_form, sol, ufl.TrialFunction(W))
t_jit0 = time.perf_counter()
res_c = fem.form(res_form)
jac_c = fem.form(jac_form)
t_jit = time.perf_counter() - t_jit0
F_mass = MASS * GRAV / (2 * np.pi) / (MU0 * H * H)   # point load on w, 2*pi dropped

# ---- constraints -------------------------------------------------------------
fdim = msh.topology.dim - 1
def facets(marker):
    return mesh.locate_entities_boundary(msh, fdim, marker)
top = facets(lambda x: np.isclose(x[1], L0 / H))
bottom = facets(lambda x: np.isclose(x[1], 0.0))
inner = facets(lambda x: np.isclose(x[0], A / H))
outer = facets(lambda x: np.isclose(x[0], B / H))
uz_top = fem.locate_dofs_topological(W.sub(0).sub(1), fdim, top)
uz_bot = fem.locate_dofs_topological(W.sub(0).sub(1), fdim, bottom)
phi_in = fem.locate_dofs_topological(W.sub(2), fdim, inner)
c0, c1 = args.coverage[0] * L0 / H, args.coverage[1] * L0 / H
ctol = COVERAGE_TOL * L0 / H
phi_out = fem.locate_dofs_geometrical(
    (W.sub(2), W.sub(2).collapse()[0]),
    lambda x: np.isclose(x[0], B / H) & (x[1] >= c0 - ctol) & (x[1] <= c1 + ctol))[0]
n_full = W.dofmap.index_map.size_local * W.dofmap.index_map_bs
fixed = np.zeros(n_full, dtype=bool)
fixed[uz_top] = fixed[phi_in] = fixed[phi_out] = True
ur_clamped = np.zeros(0, dtype=np.int32)
if args.ends == "clamped":
    ur_clamped = np.concatenate([fem.locate_dofs_topological(W.sub(0).sub(0), fdim, top),
                                 fem.locate_dofs_topological(W.sub(0).sub(0), fdim, bottom)])
    fixed[ur_clamped] = True
tied = np.zeros(n_full, dtype=bool)
tied[uz_bot] = True
free = np.flatnonzero(~fixed & ~tied)
held = args.held > 0.0                    # w prescribed: not an unknown
n_red = free.size + (0 if held else 1)    # + w
w_col = n_red - 1
# T: n_full x n_red, T[free[k], k] = 1, T[bottom u_z, w] = 1
rows = np.concatenate([free, [] if held else uz_bot]).astype(PETSc.IntType)
cols = np.concatenate([np.arange(free.size),
                       [] if held else np.full(uz_bot.size, w_col)]).astype(PETSc.IntType)
order = np.argsort(rows)
rows, cols = rows[order], cols[order]
indptr = np.zeros(n_full + 1, dtype=PETSc.IntType)
np.add.at(indptr, rows + 1, 1)
indptr = np.cumsum(indptr).astype(PETSc.IntType)
T = PETSc.Mat().createAIJ([n_full, n_red], csr=(indptr, cols, np.ones(rows.size)), comm=comm)
T.assemble()

K = create_matrix(jac_c)
rvec = create_vector(res_c)
Kred = None
r_red = PETSc.Vec().createSeq(n_red, comm=comm)
d_red = PETSc.Vec().createSeq(n_red, comm=comm)
ksp = PETSc.KSP().create(comm)
ksp.setType("preonly")
pc = ksp.getPC()
pc.setType("lu")
if args.lu != "petsc":
    pc.setFactorSolverType(args.lu)
# PETSc options from the environment (PETSC_OPTIONS), e.g. MUMPS's workspace
# "-mat_mumps_icntl_14 100" (percent above its estimate)
ksp.setFromOptions()
t_setup = time.perf_counter() - t_setup0

stats = {"assembly": 0.0, "lu": 0.0, "newton": 0}

def residual_reduced():
    t0 = time.perf_counter()
    with rvec.localForm() as loc:
        loc.set(0.0)
    assemble_vector(rvec, res_c)
    T.multTranspose(rvec, r_red)
    if not held:
        r_red.setValue(w_col, r_red.getValue(w_col) + F_mass)
    r_red.assemble()
    stats["assembly"] += time.perf_counter() - t0
    return r_red.norm(PETSc.NormType.INFINITY)

def newton(label):
    global Kred
    xa = sol.x.array
    fnorm = residual_reduced()
    it = 0
    while not fnorm <= FNORM_TOL:  # a NaN residual is not converged either
        if it == MAX_NEWTON:
            raise RuntimeError("%s: Newton did not converge (residual %.3g)" % (label, fnorm))
        t0 = time.perf_counter()
        K.zeroEntries()
        assemble_matrix(K, jac_c)
        K.assemble()
        if Kred is None:
            Kred = K.PtAP(T)
            ksp.setOperators(Kred)
        else:
            K.PtAP(T, Kred)
        stats["assembly"] += time.perf_counter() - t0
        t0 = time.perf_counter()
        ksp.setOperators(Kred)
        ksp.solve(r_red, d_red)
        stats["lu"] += time.perf_counter() - t0
        # a failed factorization (e.g. MUMPS out of workspace) must not pass
        # for a step: KSP preonly reports it only here
        if ksp.getConvergedReason() < 0 or not np.all(np.isfinite(d_red.getArray())):
            raise RuntimeError("%s: the LU solve failed (KSP reason %d)"
                               % (label, ksp.getConvergedReason()))
        d = d_red.getArray()
        x_old = xa.copy()
        # backtracking on the max-norm (only the loaded reference needs it)
        step, f_new = 1.0, np.inf
        while step > 1e-4:
            xa[:] = x_old
            if held:
                xa[free] -= step * d
            else:
                xa[free] -= step * d[:-1]
                xa[uz_bot] -= step * d[-1]
            try:
                f_new = residual_reduced()
            except Exception:
                f_new = np.inf
            if np.isfinite(f_new) and (f_new < fnorm or f_new <= FNORM_TOL):
                break
            step *= 0.5
        fnorm = f_new
        it += 1
    stats["newton"] += it
    return it

def probe():
    """w, inner and outer radius at mid-length (the node row at Z = L0/2)."""
    xa = sol.x.array
    V0c, m0 = W.sub(0).sub(0).collapse()
    coords = V0c.tabulate_dof_coordinates()
    zmid = 0.5 * L0 / H
    sel_in = np.flatnonzero(np.isclose(coords[:, 0], A / H) & np.isclose(coords[:, 1], zmid))
    sel_out = np.flatnonzero(np.isclose(coords[:, 0], B / H) & np.isclose(coords[:, 1], zmid))
    ur_in = xa[np.asarray(m0)[sel_in[0]]]
    ur_out = xa[np.asarray(m0)[sel_out[0]]]
    w = xa[uz_bot[0]]
    return (L0 / H - w), (A / H + ur_in), (B / H + ur_out)

phi_space, phi_all = W.sub(2).collapse()
phi_all = np.asarray(phi_all)
V_last = [0.0]

def set_voltage(V):
    """The electrodes at V, and the potential inside started from the last
    level's scaled by V / V_last (from 0 V: the long tube's logarithmic
    profile), as a user continuing in V starts the field: the bore's
    potential alone, over a one-element jump, left the 250 V level's start
    with a field ~1/dr in the first element row (32x688 clamped: Newton's
    backtracking stalled there, then MUMPS reported a singular matrix)."""
    xa = sol.x.array
    if V_last[0] != 0.0:
        xa[phi_all] *= V / V_last[0]
    elif V != 0.0:
        g = fem.Function(phi_space)
        g.interpolate(lambda x: (V / V0) * np.log((B / H) / x[0]) / np.log(B / A))
        xa[phi_all] = g.x.array
    xa[phi_in] = V / V0
    xa[phi_out] = 0.0
    V_last[0] = V

def hold_force():
    """Force on the bottom cap (N): the free residual's bottom u_z rows, as
    hfdea's hold_force_N (2*pi mu0 H^2 per unit of the scaled residual)."""
    with rvec.localForm() as loc:
        loc.set(0.0)
    assemble_vector(rvec, res_c)
    return -float(np.sum(rvec.getArray()[uz_bot])) * 2.0 * np.pi * MU0 * H * H

t_solve0 = time.perf_counter()
set_voltage(0.0)
if held:
    # start from the uniform incompressible stretch (u_z = (lambda - 1)(Z - L0),
    # u_r = R (lambda^-1/2 - 1)), as hfdea starts from the long tube; clamped,
    # u_r is brought to 0 at the ends over a wall thickness (exp(-Z/H)), as
    # hfdea's start does (from the end element alone hfdea took 39 Newton
    # steps at 8x2752)
    lam = args.held
    if args.ends == "clamped":
        blend = lambda x: -np.expm1(-x[1]) * -np.expm1(-(L0 / H - x[1]))
    else:
        blend = lambda x: 1.0
    for sub, f in ((0, lambda x: x[0] * (lam ** -0.5 - 1.0) * blend(x)),
                   (1, lambda x: (lam - 1.0) * (x[1] - L0 / H))):
        Vs, dofs = W.sub(0).sub(sub).collapse()
        g = fem.Function(Vs)
        g.interpolate(f)
        sol.x.array[np.asarray(dofs)] = g.x.array
    sol.x.array[uz_bot] = (1.0 - lam) * L0 / H
    sol.x.array[ur_clamped] = 0.0         # clamped: the ends keep their radius
per_level = [newton("reference")]
l0, a0, b0 = probe()
f0 = hold_force() if held else 0.0
for V in LEVELS[1:]:
    set_voltage(V)
    per_level.append(newton("%g V" % V))
t_solve = time.perf_counter() - t_solve0
l, a, b = probe()
f1 = hold_force() if held else 0.0
print("code=fenicsx mesh=%dx%d dofs=%d newton=%d per_level=%s setup_s=%.4f jit_s=%.4f "
      "import_s=%.4f solve_s=%.4f assembly_s=%.4f lu_s=%.4f lu=%s axial=%.10e inner=%.10e "
      "outer=%.10e hold0=%.10e blocked=%.10e" % (
          args.nr, args.nz, n_red, stats["newton"], ",".join(map(str, per_level)), t_setup, t_jit,
          t_import, t_solve, stats["assembly"], stats["lu"], args.lu, l / l0 - 1, a / a0 - 1,
          b / b0 - 1, f0, f0 - f1))
sys.stdout.flush()
