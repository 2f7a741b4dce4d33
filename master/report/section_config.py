"""Section 10: the run's configuration, verbatim and collapsed.
"""

from report_html import esc, missing


def config_section(run):
    """The verbatim config, collapsed: it is there to check a run against, not to read first."""
    if run.config is None:
        return missing("config.textproto is absent from the run directory.")
    return ("<details class=\"config\"><summary>Configuration (config.textproto, verbatim; "
            f"{len(run.config.splitlines())} lines)</summary>\n<pre>" + esc(run.config) + "</pre></details>\n")
