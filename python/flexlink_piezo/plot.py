"""Pictures of a sweep's table: a heat map over two parameters, a line over one (Agg backend)."""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")  # files only: no display on a cluster node or in CI
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

LABELS = {
    "peak_abs_strain": "peak |strain| [1]",
    "settling_time": "2 % settling time [s]",
    "residual_rms_strain": "residual RMS strain [1]",
    "max_abs_voltage": "largest |applied voltage| [V]",
    "max_abs_voltage_request": "largest |requested voltage| [V]",
    "saturation_time": "time in saturation [s]",
}


def plot_sweep(table: pd.DataFrame, params: list[str], metric: str, path: str | os.PathLike[str]) -> None:
    """Writes a heat map of `metric` over two `params`, or a line plot over one. Failed points
    (and NaN figures, e.g. a run that never settled) are left blank."""
    if metric not in table:
        raise ValueError(f"the table has no column {metric!r}")
    label = LABELS.get(metric, metric)
    values = table[metric].where(table["error"] == "") if "error" in table else table[metric]
    fig, ax = plt.subplots(figsize=(7, 5), dpi=110)
    try:
        if len(params) == 1:
            (p,) = params
            order = np.argsort(table[p].to_numpy(), kind="stable")
            ax.plot(table[p].to_numpy()[order], values.to_numpy()[order], marker="o")
            ax.set_xlabel(p)
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
        elif len(params) == 2:
            px, py = params
            grid = (
                pd.DataFrame({px: table[px], py: table[py], metric: values})
                .pivot_table(index=py, columns=px, values=metric, aggfunc="first", dropna=False)
                .sort_index()
                .sort_index(axis=1)
            )
            x, y = grid.columns.to_numpy(dtype=float), grid.index.to_numpy(dtype=float)
            z = np.ma.masked_invalid(grid.to_numpy(dtype=float))
            mesh = ax.pcolormesh(x, y, z, shading="nearest", cmap="viridis")
            fig.colorbar(mesh, ax=ax, label=label)
            ax.set_xlabel(px)
            ax.set_ylabel(py)
        else:
            raise ValueError(f"a plot needs one or two swept parameters, got {params}")
        ax.set_title(f"{label} over {' × '.join(params)}")
        fig.tight_layout()
        fig.savefig(path)
    finally:
        plt.close(fig)
