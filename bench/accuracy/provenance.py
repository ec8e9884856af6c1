"""The machine, the commit and the plugin build that a report names."""
import datetime
import os
import platform
import subprocess

from .common import REPO


def machine():
    """Host, CPU model, cores and kernel, for the page's header."""
    cpu = "unknown CPU"
    try:
        for l in open("/proc/cpuinfo"):
            if l.startswith("model name"):
                cpu = l.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{platform.node()}, {cpu}, {os.cpu_count()} cores, {platform.system()} " \
           f"{platform.release()}"


def git(*args):
    """git's output in the repository, or "" where git is missing or fails."""
    try:
        return subprocess.run(["git", "-C", REPO] + list(args), capture_output=True, text=True,
                              timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def plugin_stamp():
    """The plugin's build time: the header says whether it was rebuilt during the runs."""
    plugin = os.path.join(REPO, "build", "planedemplugin.so")
    try:
        return datetime.datetime.fromtimestamp(os.path.getmtime(plugin)).strftime(
            "%Y-%m-%d %H:%M:%S")
    except OSError:
        return "?"
