"""The look shared by every figure: formats, sizes, colors, fonts. Imports nothing heavy, so that
the command line can offer these as choices and defaults before numpy or matplotlib is loaded."""

FORMATS = ("png", "pdf", "svg")
# Okabe-Ito: distinguishable with the common color-vision deficiencies and in grayscale print.
STRATEGY_COLORS = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442",
                   "#000000")
REPLICATE_COLOR = STRATEGY_COLORS[3]
COLUMN_WIDTH = 3.4  # inches: one column of a two-column paper
FONT_PT = 8
BAND_ALPHA = 0.22
DASHED = (0, (3, 2))  # the ensemble mean; three dashes fit a legend handle
FIGURE_SIZES = {"trajectory": (COLUMN_WIDTH, 4.0), "trajectory-side": (7.0, 2.4),
                "lambda": (COLUMN_WIDTH, 2.4), "simplex": (COLUMN_WIDTH, 3.1),
                "validation": (COLUMN_WIDTH, 2.6), "sweep": (COLUMN_WIDTH, 2.6),
                "sweep_map": (COLUMN_WIDTH, 2.8)}
RC_PARAMS = {
    "font.size": FONT_PT, "axes.labelsize": FONT_PT, "axes.titlesize": FONT_PT,
    "xtick.labelsize": FONT_PT, "ytick.labelsize": FONT_PT, "legend.fontsize": FONT_PT,
    "legend.frameon": False, "legend.handlelength": 2.0, "legend.columnspacing": 1.0,
    "legend.handletextpad": 0.4, "legend.borderaxespad": 0.1, "legend.borderpad": 0.2,
    "legend.labelspacing": 0.3, "lines.linewidth": 1.1,
    "axes.linewidth": 0.6, "xtick.major.width": 0.6, "ytick.major.width": 0.6,
    "xtick.minor.width": 0.5, "ytick.minor.width": 0.5, "axes.spines.top": False,
    "axes.spines.right": False, "mathtext.fontset": "dejavusans", "pdf.fonttype": 42,
    "svg.hashsalt": "popsim", "figure.constrained_layout.use": True,
}


class Style:
    """The look of one figure beyond the house style: its size in inches, the resolution of a
    PNG (dots per inch), the time axis (auto: logarithmic for a tuned run over two decades or
    more; linear; log) and a title above it (None: none)."""

    def __init__(self, width, height, dpi=300, time_axis="auto", title=None):
        self.width, self.height, self.dpi = width, height, dpi
        self.time_axis, self.title = time_axis, title

    @classmethod
    def of(cls, figure, layout="stacked", width=None, height=None, **choices):
        """The style of `figure` (trajectory, lambda, simplex, validation, sweep, sweep_map) at
        its default size for the layout, or `width` / `height` where given; `choices` are the
        other arguments."""
        side = figure == "trajectory" and layout == "side"
        default_width, default_height = FIGURE_SIZES["trajectory-side" if side else figure]
        return cls(width or default_width, height or default_height, **choices)
