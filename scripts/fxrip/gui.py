"""The FXRIP window (thesis 5.5, Fig. 5.6): a sequence's frames with their Canny outlines drawn in,
sliders for the denoising strength and Canny's c2 that redraw them at once, clicks that pick the
three reference markers of the shown frame or the fragment, and a Track button that runs the batch
tracking (fxrip.tracking) with the chosen methods and lists every pair's velocity and rotation.
The window works on the same sequence files as `fxrip.py track`; reference points picked here
replace the file's for that frame.

--screenshot FILE (for tests, under Xvfb) lays the window out, applies --pick and --track as if
clicked, and saves the window as a PNG before it closes."""
import tkinter as tk
from tkinter import ttk

import cv2
import numpy as np

from fxrip import enhance, tracking
from fxrip.errors import InputError
from fxrip.images import read_grey, to_uint8

VIEW = 640  # the image's longest side on screen, px


class FxripWindow:
    def __init__(self, root, frames, scale, options):
        self.root, self.frames, self.scale, self.options = root, frames, scale, options
        self.refs = [f.refs.copy() for f in frames]
        self.pick = None
        self.current = 0
        self.rows = []
        root.title("FXRIP - flash X-ray image processing")
        self.canvas = tk.Canvas(root, background="black", highlightthickness=0)
        self.canvas.grid(row=0, column=0, rowspan=8, padx=4, pady=4)
        self.canvas.bind("<Button-1>", self.clicked)
        self.frame_scale = self._slider("frame", 0, len(frames) - 1, 0, 1, 0)
        self.strength = self._slider("denoising strength", 0, 100, options.strength, 1, 1)
        self.c2 = self._slider("Canny c2 (c1 = c2 / 2)", 5, 100, options.c2, 1, 2)
        self.mode = tk.StringVar(value="fragment")
        modes = ttk.Frame(root)
        modes.grid(row=3, column=1, sticky="w")
        ttk.Radiobutton(modes, text="pick fragment", variable=self.mode, value="fragment").pack(anchor="w")
        ttk.Radiobutton(modes, text="pick reference points", variable=self.mode, value="refs").pack(anchor="w")
        methods = ttk.Frame(root)
        methods.grid(row=4, column=1, sticky="w")
        self.methods = {m: tk.BooleanVar(value=True) for m in ("pma", "nr", "nrplus")}
        for m, var in self.methods.items():
            ttk.Checkbutton(methods, text=m.upper() if m != "nrplus" else "NR+", variable=var).pack(side="left")
        ttk.Button(root, text="Track", command=self.track).grid(row=5, column=1, sticky="we")
        self.status = tk.StringVar(value="click the fragment, then Track")
        ttk.Label(root, textvariable=self.status, wraplength=360).grid(row=6, column=1, sticky="w")
        self.table = tk.Text(root, width=52, height=14, font=("TkFixedFont", 9))
        self.table.grid(row=7, column=1, sticky="n")
        self.ref_clicks = []
        self.redraw()

    def _slider(self, label, low, high, value, step, row):
        box = ttk.Frame(self.root)
        box.grid(row=row, column=1, sticky="we", padx=4)
        ttk.Label(box, text=label).pack(anchor="w")
        var = tk.DoubleVar(value=value)
        tk.Scale(box, from_=low, to=high, resolution=step, orient="horizontal", variable=var, length=340,
                 command=lambda _: self.redraw()).pack(anchor="w")
        return var

    def redraw(self):
        self.current = int(self.frame_scale.get())
        self.options.strength, self.options.c2 = float(self.strength.get()), float(self.c2.get())
        image8 = enhance.denoise(to_uint8(read_grey(self.frames[self.current].image)), self.options.denoise,
                                 self.options.strength)
        edges = enhance.closed_edges(enhance.edges(image8, self.options.c2))
        rgb = cv2.cvtColor(image8, cv2.COLOR_GRAY2RGB)
        rgb[edges > 0] = (255, 40, 40)
        self.zoom = VIEW / max(rgb.shape[:2])
        shown = cv2.resize(rgb, (round(rgb.shape[1] * self.zoom), round(rgb.shape[0] * self.zoom)))
        header = f"P6 {shown.shape[1]} {shown.shape[0]} 255 ".encode()
        self.photo = tk.PhotoImage(data=header + shown.tobytes(), format="PPM")
        self.canvas.configure(width=shown.shape[1], height=shown.shape[0])
        self.canvas.delete("all")
        self.canvas.create_image(0, 0, image=self.photo, anchor="nw")
        for x, y in self.refs[self.current]:
            self._mark(x, y, "#40c0ff", 6)
        if self.pick is not None and self.current == 0:
            self._mark(*self.pick, "#60ff60", 4)

    def _mark(self, x, y, colour, r):
        u, v = x * self.zoom, y * self.zoom
        self.canvas.create_oval(u - r, v - r, u + r, v + r, outline=colour, width=2)

    def clicked(self, event):
        x, y = event.x / self.zoom, event.y / self.zoom
        if self.mode.get() == "fragment":
            self.set_pick(x, y)
            return
        self.ref_clicks.append((x, y))
        if len(self.ref_clicks) == 3:
            self.refs[self.current] = np.array(self.ref_clicks)
            self.ref_clicks = []
            self.status.set(f"frame {self.current}: reference points set")
        self.redraw()

    def set_pick(self, x, y):
        self.pick = (x, y)
        self.frame_scale.set(0)
        self.status.set(f"fragment at ({x:.0f}, {y:.0f}) px of frame 0")
        self.redraw()

    def track(self):
        if self.pick is None:
            self.status.set("pick the fragment in frame 0 first")
            return
        methods = [m for m, var in self.methods.items() if var.get()]
        frames = [tracking_frame(f, refs) for f, refs in zip(self.frames, self.refs)]
        try:
            self.rows = tracking.track(frames, self.scale, [np.array(self.pick)], self.options, methods)
        except InputError as error:
            self.status.set(str(error))
            return
        self.table.delete("1.0", "end")
        self.table.insert("end", f"{'pair':>5} {'method':>6} {'vx':>8} {'vy':>8} {'rot deg':>8} {'err px':>7}\n")
        for r in self.rows:
            self.table.insert("end", f"{r['frame_a']:>2}-{r['frame_b']:<2} {r['method']:>6} {r['vx']:8.1f} "
                                     f"{r['vy']:8.1f} {r['rotation_deg']:8.2f} {r['matching_error_px']:7.2f}\n")
        self.status.set(f"{len(self.rows)} rows: {len(frames) - 1} pairs x {len(methods)} methods")


def tracking_frame(frame, refs):
    return type(frame)(frame.image, frame.time, refs)


def screenshot(root, path):
    """The window as a PNG (through the X server: Pillow's ImageGrab, Xvfb in tests)."""
    from PIL import ImageGrab
    root.update()
    x, y = root.winfo_rootx(), root.winfo_rooty()
    w, h = root.winfo_width(), root.winfo_height()
    ImageGrab.grab(bbox=(x, y, x + w, y + h)).save(path)


def run(frames, scale, options, pick=None, track=False, screenshot_path=None):
    root = tk.Tk()
    window = FxripWindow(root, frames, scale, options)
    if pick is not None:
        window.set_pick(*pick)
    if track:
        window.track()
    if screenshot_path:
        root.update()
        root.after(200, lambda: (screenshot(root, screenshot_path), root.destroy()))
    root.mainloop()
    return window
