"""PNG plots of an MDI-BT run (matplotlib, Agg: no display needed)."""

from __future__ import annotations

from pathlib import Path
from typing import Any


def write_plots(folder: Path, mode: str, res: dict[str, Any], det: dict[str, Any]) -> list[str]:
    """Rule growth per scenario (the paper's Fig. 7) and exact/plausible by level."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = []
    fig, ax = plt.subplots(figsize=(6, 3.4), dpi=90)
    offset = 0
    for scenario, d in det.items():
        curve = d["rules_after_each"]
        start = offset if mode == "inc" else 0
        xs = range(start + 1, start + len(curve) + 1)
        ax.plot(list(xs), curve, label=scenario, linewidth=1.4)
        offset += len(curve)
    ax.axhline(512, color="grey", linestyle="--", linewidth=0.8, label="paper: 512 at the end")
    ax.set_xlabel("instructions seen" + (" (all scenarios in order)" if mode == "inc" else ""))
    ax.set_ylabel("rules in memory")
    ax.set_title(f"Rule growth ({mode})")
    ax.legend(fontsize=7)
    fig.tight_layout()
    name = f"rules_{mode}.png"
    fig.savefig(folder / name)
    plt.close(fig)
    names.append(name)

    fig, axes = plt.subplots(1, 2, figsize=(7.5, 3.2), dpi=90, sharey=True)
    scenarios = list(res["scenarios"])
    width = 0.8 / max(1, len(scenarios))
    for ax, key in zip(axes, ("exact", "plausible"), strict=True):
        for i, scenario in enumerate(scenarios):
            levels = res["scenarios"][scenario]["levels"]
            values = [levels[str(lv)][key] * 100 for lv in (1, 2, 3)]
            ax.bar([lv + (i - len(scenarios) / 2 + 0.5) * width for lv in (1, 2, 3)], values,
                   width=width, label=scenario)
        ax.set_xticks([1, 2, 3])
        ax.set_xlabel("level")
        ax.set_title(f"{key} by level ({mode})")
        ax.set_ylim(0, 100)
    axes[0].set_ylabel("%")
    axes[1].legend(fontsize=7)
    fig.tight_layout()
    name = f"levels_{mode}.png"
    fig.savefig(folder / name)
    plt.close(fig)
    names.append(name)
    return names
