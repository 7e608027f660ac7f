"""What the examples share: their command line (--out, --quick), the
repository's scenarios, and headless plotting.

Every example writes its figure into --out (default out/examples) and
prints its numbers; --quick swaps the axisymmetric model for the exact long
tube (model: analytic, milliseconds a run), which the tests use."""
import argparse
import os

import matplotlib

matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))  # no display needed
import matplotlib.pyplot as plt  # noqa: E402

import hfdea  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PERCENT = 100.0   # strain fraction -> %
KV = 1e-3         # V -> kV
UM = 1e6          # m -> um


def arguments(doc, extra=None):
    """The parsed command line of an example (doc: its docstring)."""
    p = argparse.ArgumentParser(description=doc.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default=os.path.join("out", "examples"),
                   help="folder of the figure (default out/examples)")
    p.add_argument("--quick", action="store_true",
                   help="the exact long tube instead of the axisymmetric model")
    if extra:
        extra(p)
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    return a


def scenario(name, quick):
    """scenarios/<name>.yaml, with --quick's analytic model."""
    s = hfdea.Scenario.load(os.path.join(REPO, "scenarios", name + ".yaml"))
    if quick:
        s.set("model", "analytic").drop_unused()
    return s


def save(fig, out, name):
    """Save fig as out/name and say where."""
    path = os.path.join(out, name)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {path}")
    return path
