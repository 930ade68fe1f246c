"""`stewartlab-report F.h5 --animate TRIAL`: the platform of one kept trial moving, from the
file alone (/model and the trial's /timeseries): the base, the legs coloured by their actuator
force (colorbar in kN), the plate, and the reference pose q_d as a grey ghost; beside it the
position error with a cursor, since the motion (centimetres) is small against the platform
(metres). MP4 through ffmpeg when Matplotlib finds it, a GIF (Pillow) otherwise."""
import os

import matplotlib.pyplot as plt
import numpy as np
from matplotlib import animation
from matplotlib.colors import Normalize
from mpl_toolkits.mplot3d.art3d import Line3DCollection

from stewartlab.kinematics import top_joints
from stewartlab.figures.signals import signal

FPS = 20
MIN_FRAMES, MAX_FRAMES = 40, 150  # a short run plays slowed down, a long one sped up


def frame_rows(t, fps=FPS):
    """Sample rows to draw: real time at `fps` when that gives between MIN_ and MAX_FRAMES."""
    count = int(np.clip(round((t[-1] - t[0]) * fps), MIN_FRAMES, MAX_FRAMES))
    return np.unique(np.linspace(0, t.size - 1, min(count, t.size)).round().astype(int))


def closed(points):
    return np.vstack([points, points[:1]])


def animate_trial(results, trial, controller, out_dir):
    """Writes the animation; returns its file name (in out_dir)."""
    signals = results.timeseries(trial, [controller])
    t, q = signal(signals, controller, "q")
    _, q_des = signal(signals, controller, "q_des")
    _, force = signal(signals, controller, "force")
    _, e = signal(signals, controller, "e")
    model = results.model
    plate, ghost = top_joints(model, q), top_joints(model, q_des)
    base = model.base_points
    limit = max(float(np.nanmax(np.abs(force))) / 1e3, 1e-9)
    norm = Normalize(-limit, limit)
    cmap = plt.cm.plasma  # no near-white middle: a leg at zero force stays visible

    fig = plt.figure(figsize=(11, 5.5))
    grid = fig.add_gridspec(1, 2, width_ratios=(1.5, 1))
    ax = fig.add_subplot(grid[0], projection="3d")
    side = fig.add_subplot(grid[1])
    span = np.abs(base[:, :2]).max() * 1.1
    ax.set_xlim(-span, span)
    ax.set_ylim(-span, span)
    ax.set_zlim(0, float(np.nanmax(plate[..., 2])) * 1.15)
    ax.set_xlabel("X (m)")
    ax.set_ylabel("Y (m)")
    ax.set_zlabel("Z (m)")
    ax.plot(*closed(base).T, color="k", linewidth=2)
    ghost_line, = ax.plot([], [], [], color="0.6", linestyle="--", linewidth=1.5,
                          label="reference pose q_d")
    plate_line, = ax.plot([], [], [], color="tab:green", linewidth=2.5, label="plate")
    legs = Line3DCollection([], cmap=cmap, norm=norm, linewidths=3)
    ax.add_collection3d(legs)
    bar = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, shrink=0.6, pad=0.1)
    bar.set_label("actuator force (kN)")
    ax.legend(loc="upper left", bbox_to_anchor=(0, 1.02), fontsize=8, frameon=False)
    for k, axis in enumerate("XYZ"):
        side.plot(t, e[:, k] * 1e3, label=f"e_{axis}")
    cursor = side.axvline(t[0], color="k", linewidth=0.8)
    side.set_xlabel("t (s)")
    side.set_ylabel("position error e (mm)")
    side.grid(True, alpha=0.3)
    side.legend(loc="upper left", bbox_to_anchor=(1.01, 1), frameon=False)
    title = fig.suptitle("")
    fig.tight_layout(rect=(0, 0, 1, 0.94))

    def draw(row):
        ghost_line.set_data_3d(*closed(ghost[row]).T)
        plate_line.set_data_3d(*closed(plate[row]).T)
        legs.set_segments([[base[i], plate[row, i]] for i in range(6)])
        legs.set_array(force[row] / 1e3)
        cursor.set_xdata([t[row], t[row]])
        title.set_text(f"{controller}, trial {trial}: t = {t[row]:.3f} s")
        return ghost_line, plate_line, legs, cursor, title

    movie = animation.FuncAnimation(fig, draw, frames=frame_rows(t), blit=False)
    if animation.writers.is_available("ffmpeg"):
        name, writer = f"animation-trial{trial}.mp4", animation.FFMpegWriter(fps=FPS)
    else:
        name, writer = f"animation-trial{trial}.gif", animation.PillowWriter(fps=FPS)
    movie.save(os.path.join(out_dir, name), writer=writer, dpi=80)
    plt.close(fig)
    return name
