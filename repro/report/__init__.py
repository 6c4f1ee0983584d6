"""The results pages: numbers read from result files (``tables``), rendered with Jinja2 (``render``)."""

from repro.report.render import update_readme, write_report, write_results_page

__all__ = ["update_readme", "write_report", "write_results_page"]
