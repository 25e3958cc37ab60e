# %% [markdown]
# # rotorsim in a notebook
#
# A start-up through the critical speed with rotor-to-stator rub (the paper's Fig. 9), its
# orbit, and a small clearance sweep into a DataFrame. The `# %%` markers make this file a
# notebook in Jupyter (jupytext), VS Code or Spyder; `python tour.py` runs it as a script and
# writes the figure to `fig9-orbit.png`.
#
# Install first: `pip install ./crates/rotorsim-py` (from the repository root), and
# optionally `pip install matplotlib pandas`.

# %%
import numpy as np

import rotorsim

case = rotorsim.Case.paper("fig9-torsion-stiff-rub")
result = rotorsim.run(case)
print(result)
s = result.summary  # the keys and values of the CLI's summary.json
print(f"outcome: {s['outcome_description']}")
print(f"R_max = {s['r_max_m']:.3e} m at t = {s['t_at_r_max_s']:.3f} s ({s['speed_at_r_max_rpm']:.0f} rpm)")
print(f"{s['contact_count']} contacts, first at {s['first_contact_speed_rpm']:.0f} rpm")

# %% [markdown]
# The time series are numpy float64 arrays on the 1 ms output grid, in SI units:
# `result.t` (s), `result.x`, `result.y` (m), `result.speed_rpm`, `result.psi` (rad), and every
# recorded column by name in `result.columns`.

# %%
delta = 1.7e-5
try:
    import matplotlib

    if __name__ == "__main__":  # a script: draw to a file, no window
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None
    print("matplotlib is not installed: no plot")

if plt is not None:
    fig, (ax_orbit, ax_y) = plt.subplots(1, 2, figsize=(11, 4.5))
    ax_orbit.plot(result.x * 1e6, result.y * 1e6, lw=0.4)
    phi = np.linspace(0, 2 * np.pi, 400)
    ax_orbit.plot(delta * 1e6 * np.cos(phi), delta * 1e6 * np.sin(phi), "k--", lw=0.8, label="clearance")
    onsets = np.searchsorted(result.t, result.contacts["start_s"])
    onsets = onsets[onsets < len(result)]
    ax_orbit.plot(result.x[onsets] * 1e6, result.y[onsets] * 1e6, "r.", ms=3, label="contact onsets")
    ax_orbit.set(xlabel="X (um)", ylabel="Y (um)", title="Fig. 9 orbit", aspect="equal")
    ax_orbit.legend(loc="upper right")
    ax_y.plot(result.t, result.y * 1e6, lw=0.4)
    ax_y.set(xlabel="t (s)", ylabel="Y (um)", title="Y(t)")
    fig.tight_layout()
    fig.savefig("fig9-orbit.png", dpi=110)

# %% [markdown]
# ## A clearance sweep
#
# `rotorsim.sweep` runs the variations on all cores and returns one row per run, in order: a
# pandas DataFrame when pandas is installed, otherwise a dict of arrays.

# %%
clearances = np.linspace(1.4e-5, 2.8e-5, 8)
table = rotorsim.sweep(case, {"stator.clearance_m": clearances})
columns = ["stator.clearance_m", "outcome", "r_max_m", "contact_count", "stop_time_s", "energy.friction_work_j"]
try:
    print(table[columns].to_string(index=False, float_format="{:.4g}".format))
except (TypeError, KeyError, AttributeError):  # a dict of arrays without pandas
    for k in columns:
        print(k, table[k])
