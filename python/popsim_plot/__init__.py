"""Figures from popsim's output files: the code behind tools/plot.py."""
