"""What the Blender tests share: running a tool, and running a check script inside Blender."""
import json
import os
import subprocess
import sys

# Blender's Python takes its standard library from the first python3 on PATH: a pyenv one (this
# machine's) has no numpy, which the glTF importer needs. Run it with the system's.
BLENDER_ENV = {k: v for k, v in os.environ.items() if not k.startswith("PYENV")}
BLENDER_ENV["PATH"] = "/usr/local/bin:/usr/bin:/bin"


def run(*args, env=None):
    """The command's stdout; exits the test with its output when it fails."""
    done = subprocess.run(args, capture_output=True, text=True, env=env)
    if done.returncode != 0:
        sys.exit("%s failed (exit %d):\n%s%s" % (args[0], done.returncode, done.stdout, done.stderr))
    return done.stdout


def blender(check, request, folder):
    """Runs `check` in Blender headless with `request` as its JSON input; returns its JSON output."""
    request_path, answer = os.path.join(folder, "in.json"), os.path.join(folder, "out.json")
    with open(request_path, "w") as f:
        json.dump(request, f)
    run("blender", "-b", "--factory-startup", "--python-exit-code", "1", "--python", check, "--", request_path, answer,
        env=BLENDER_ENV)
    with open(answer) as f:
        return json.load(f)
