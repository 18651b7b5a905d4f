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
                "validation": (COLUMN_WIDTH, 2.6)}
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
    """What the command line says about the look: sizes, format, axes, title."""

    def __init__(self, args, width, height):
        self.width = args.width or width
        self.height = args.height or height
        self.dpi, self.time_axis, self.title = args.dpi, args.time_axis, args.title
