"""shearbox report: a run's results folder -> the paper's figures and a verdict on its claims.

Usage:  PYTHONPATH=report /usr/bin/python3 -m shearbox_report RESULTS_DIR [--compare DIR ...] [--out DIR]
See docs/report.md.
"""
