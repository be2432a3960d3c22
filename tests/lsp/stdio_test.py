#!/usr/bin/env python3
"""The server as a process: framing on real pipes, debounced diagnostics, malformed headers
survived, exit codes, and the command line (--help, --version, unknown options).

No verdict depends on timing: waits are bounded only to end a hang (WAIT), far beyond what any
answer takes on a loaded machine, and the debounce is long enough that a burst written at once
is never split."""
import atexit
import json
import queue
import subprocess
import sys
import threading
import time

SERVER = sys.argv[1]
# "with-tracer": the server answers lightshop/tracePixel (built with the interpreter).
HAS_TRACER = len(sys.argv) > 2 and sys.argv[2] == "with-tracer"
failures = []
WAIT = 60.0  # seconds: only a hang takes this long


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def frame(obj):
    body = json.dumps(obj).encode() if not isinstance(obj, bytes) else obj
    return b"Content-Length: %d\r\n\r\n" % len(body) + body


class Client:
    started = []  # every server this test starts, ended at exit also when a check raised

    def __init__(self, *args):
        self.p = subprocess.Popen([SERVER, *args], stdin=subprocess.PIPE, stdout=subprocess.PIPE)
        Client.started.append(self.p)
        self.messages = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        out = self.p.stdout
        while True:
            headers = {}
            while True:
                line = out.readline()
                if not line:
                    return
                line = line.strip()
                if not line:
                    break
                k, _, v = line.partition(b":")
                headers[k.strip().lower()] = v.strip()
            body = out.read(int(headers[b"content-length"]))
            self.messages.put(json.loads(body))

    def send(self, obj):
        self.p.stdin.write(frame(obj) if not isinstance(obj, bytes) else obj)
        self.p.stdin.flush()

    def next(self, timeout=WAIT):
        try:
            return self.messages.get(timeout=timeout)
        except queue.Empty:
            return None

    def wait_for(self, pred, timeout=WAIT):
        end = time.time() + timeout
        seen = []
        while time.time() < end:
            m = self.next(end - time.time())
            if m is None:
                break
            seen.append(m)
            if pred(m):
                return m, seen
        return None, seen

    def finish(self, timeout=WAIT):
        try:
            return self.p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.p.kill()
            return None


@atexit.register
def end_servers():
    for p in Client.started:
        if p.poll() is None:
            p.kill()
            p.wait()


def initialize(c):
    c.send({"jsonrpc": "2.0", "id": 1, "method": "initialize", "params": {"capabilities": {}}})
    m, _ = c.wait_for(lambda m: m.get("id") == 1)
    check(m is not None and "capabilities" in m.get("result", {}), "initialize answered")
    c.send({"jsonrpc": "2.0", "method": "initialized", "params": {}})


URI = "file:///nonexistent/lightshop-stdio-test/a.lsl"
BROKEN = "LtColor main(LtVec2 p) {\n  return LtColor(q);\n}\n"


def is_diagnostics(m, version=None):
    return m.get("method") == "textDocument/publishDiagnostics" and (
        version is None or m["params"].get("version") == version)


# The command line.
r = subprocess.run([SERVER, "--help"], capture_output=True, text=True)
check(r.returncode == 0 and "usage: lightshop-lsp" in r.stdout, "--help")
r = subprocess.run([SERVER, "--version"], capture_output=True, text=True)
check(r.returncode == 0 and r.stdout.startswith("lightshop-lsp "), "--version")
r = subprocess.run([SERVER, "--no-such-option"], capture_output=True, text=True)
check(r.returncode == 2 and "unknown option" in r.stderr, "unknown options exit with 2")

# A session: diagnostics on open, debounced changes, malformed input, shutdown and exit.
c = Client("--debounce-ms", "2000")
initialize(c)
c.send({"jsonrpc": "2.0", "method": "textDocument/didOpen", "params": {"textDocument": {
    "uri": URI, "languageId": "lightshop", "version": 1, "text": BROKEN}}})
m, _ = c.wait_for(lambda m: is_diagnostics(m, 1))
check(m is not None and len(m["params"]["diagnostics"]) == 1 and
      m["params"]["diagnostics"][0]["range"]["start"]["line"] == 1, "diagnostics on open, at line 2")
# Five quick edits: one publication, for the last version.
# (written at once, so that a loaded machine cannot spread them over more than the debounce)
burst = b"".join(frame({"jsonrpc": "2.0", "method": "textDocument/didChange", "params": {
    "textDocument": {"uri": URI, "version": v},
    "contentChanges": [{"range": {"start": {"line": 1, "character": 17}, "end": {"line": 1, "character": 18}},
                        "text": "p" if v == 6 else "q"}]}}) for v in range(2, 7))
c.send(burst)
m, seen = c.wait_for(lambda m: is_diagnostics(m))
check(m is not None and m["params"]["version"] == 6, "a burst of changes is published once, for the last")
time.sleep(0.3)
extra = [x for x in iter(lambda: c.next(0.05), None)]
check(not any(is_diagnostics(x) for x in extra), "no further publication after the burst")
# Malformed framing and JSON are answered and survived.
c.send(b"Content-Length: nope\r\n\r\n")
m, _ = c.wait_for(lambda m: "error" in m)
check(m is not None and m["error"]["code"] == -32700, "bad header answered with a parse error")
c.send(b"Content-Length: 5\r\n\r\n{oops")
m, _ = c.wait_for(lambda m: "error" in m)
check(m is not None and m["error"]["code"] == -32700, "bad JSON answered with a parse error")
c.send({"jsonrpc": "2.0", "id": 7, "method": "textDocument/hover", "params": {
    "textDocument": {"uri": URI}, "position": {"line": 1, "character": 17}}})
m, _ = c.wait_for(lambda m: m.get("id") == 7)
check(m is not None and "result" in m, "requests are still answered after malformed input")
# A cancelled request is answered with RequestCancelled (the cancel is read before the request
# is handled: here it even comes first, so that the outcome does not depend on timing).
c.send(frame({"jsonrpc": "2.0", "method": "$/cancelRequest", "params": {"id": 9}}) +
       frame({"jsonrpc": "2.0", "id": 9, "method": "textDocument/hover", "params": {
           "textDocument": {"uri": URI}, "position": {"line": 1, "character": 17}}}))
m, _ = c.wait_for(lambda m: m.get("id") == 9)
check(m is not None and m.get("error", {}).get("code") == -32800, "a cancelled request is answered with -32800")
c.send({"jsonrpc": "2.0", "id": 8, "method": "shutdown"})
m, _ = c.wait_for(lambda m: m.get("id") == 8)
check(m is not None and m.get("result", 1) is None, "shutdown answered with null")
c.send({"jsonrpc": "2.0", "method": "exit"})
check(c.finish() == 0, "exit after shutdown: exit code 0")

# A scene file changed on disk re-checks the shader, with no message from the client (Neovim 0.7
# reports no file changes).
import os, tempfile
folder = tempfile.mkdtemp()
with open(os.path.join(folder, "scene.toml"), "w") as f:
    f.write('[[camera]]\nname = "camera0"\n')
shader_uri = "file://" + os.path.join(folder, "shader.lsl")
c = Client("--debounce-ms", "0")
initialize(c)
c.send({"jsonrpc": "2.0", "method": "textDocument/didOpen", "params": {"textDocument": {
    "uri": shader_uri, "languageId": "lightshop", "version": 1,
    "text": "LtColor main(LtVec2 p) {\n  return LiSampleLF(buddha, LiGetRay(0, p, LtVec2(0, 0)));\n}\n"}}})
m, _ = c.wait_for(lambda m: is_diagnostics(m, 1))
check(m is not None and len(m["params"]["diagnostics"]) == 1, "a scene name the scene lacks is an error")
with open(os.path.join(folder, "scene.toml"), "a") as f:
    f.write('\n[[lightfield]]\nname = "buddha"\npath = "buddha.lsf"\n')
m, _ = c.wait_for(lambda m: is_diagnostics(m))
check(m is not None and m["params"]["diagnostics"] == [], "the shader is re-checked when its scene changes on disk")
c.send({"jsonrpc": "2.0", "id": 2, "method": "shutdown"})
c.wait_for(lambda m: m.get("id") == 2)
c.send({"jsonrpc": "2.0", "method": "exit"})
check(c.finish() == 0, "exit code 0 again")
for name in os.listdir(folder):
    os.remove(os.path.join(folder, name))
os.rmdir(folder)

# Every kind of broken framing, with stdin left open: the framing recovers each time, requests
# are answered, and `shutdown` with `"params": null` then `exit` end the server with 0.
broken = [
    b"Content-Length: abc\r\n\r\n{\"jsonrpc\":\"2.0\"}",
    b"Content-Type: x\r\n\r\n{\"jsonrpc\":\"2.0\"}",
    b"Content-Length: 9\r\nContent-Length: 30\r\n\r\n{\"jsonrpc\":\"2.0\"}",
    b"Content-Length: 4\r\n\r\n{\"jsonrpc\":\"2.0\", \"longer\": \"than it says\"}",
]
c = Client()
initialize(c)
for i, b in enumerate(broken):
    c.send(b + frame({"jsonrpc": "2.0", "id": 100 + i, "method": "textDocument/documentSymbol",
                      "params": {"textDocument": {"uri": URI}}}))
    m, _ = c.wait_for(lambda m: m.get("id") == 100 + i)
    check(m is not None, "answered after broken framing %d" % i)
c.send({"jsonrpc": "2.0", "id": 200, "method": "shutdown", "params": None})
m, _ = c.wait_for(lambda m: m.get("id") == 200)
check(m is not None and "error" not in m and m.get("result", 1) is None, "shutdown with params null is accepted")
c.send({"jsonrpc": "2.0", "method": "exit", "params": None})
check(c.finish() == 0, "exit honoured after broken framing, stdin still open: exit code 0")
c.p.stdin.close()

# `exit` without `shutdown`: 1.
c = Client()
initialize(c)
c.send({"jsonrpc": "2.0", "method": "exit"})
check(c.finish() == 1, "exit without shutdown: exit code 1")

# The client vanishing (end of input) ends the server too.
c = Client()
initialize(c)
c.p.stdin.close()
check(c.finish() == 1, "end of input: exit code 1")

# A pixel trace that would run for long is bounded (docs/debugging.md, "Limits of a trace"): it
# is answered, its record marked truncated, and the edit, shutdown and exit sent behind it are
# all honoured.
SLOW_URI = "file:///nonexistent/lightshop-stdio-test/slow.lsl"
SLOW = ("LtColor main(LtVec2 p) {\n  LtFloat s = 0.0;\n  for (LtInt i = 0; i < 60000; ++i) {\n" +
        "    s += 1.0;\n" * 100 + "  }\n  return LtVec4(s);\n}\n")
c = Client()
initialize(c)
c.send({"jsonrpc": "2.0", "method": "textDocument/didOpen", "params": {"textDocument": {
    "uri": SLOW_URI, "languageId": "lightshop", "version": 1, "text": SLOW}}})
c.send(b"".join([
    frame({"jsonrpc": "2.0", "id": 300, "method": "lightshop/tracePixel",
           "params": {"textDocument": {"uri": SLOW_URI}, "x": 0, "y": 0, "width": 4, "height": 4}}),
    frame({"jsonrpc": "2.0", "method": "textDocument/didChange", "params": {
        "textDocument": {"uri": SLOW_URI, "version": 2}, "contentChanges": [{"text": BROKEN}]}}),
    frame({"jsonrpc": "2.0", "id": 302, "method": "textDocument/hover", "params": {
        "textDocument": {"uri": SLOW_URI}, "position": {"line": 1, "character": 17}}}),
    frame({"jsonrpc": "2.0", "id": 301, "method": "shutdown"}),
    frame({"jsonrpc": "2.0", "method": "exit"})]))
m, seen = c.wait_for(lambda m: m.get("id") == 301)
trace = [x for x in seen if x.get("id") == 300]
if HAS_TRACER:
    check(len(trace) == 1 and trace[0].get("result", {}).get("truncated", {}).get("steps") is True,
          "a long trace is answered, marked truncated at the step limit")
else:
    check(len(trace) == 1 and trace[0].get("error", {}).get("code") == -32803,
          "a server built without the interpreter answers a trace with an error that it cannot trace")
hover = [x for x in seen if x.get("id") == 302]
check(len(hover) == 1 and "error" not in hover[0], "a request behind a long trace is answered")
check(m is not None and m.get("result", 1) is None, "shutdown behind a long trace is answered")
check(c.finish() == 0, "exit behind a long trace: exit code 0")

print("%d passed, %d failed" % (0 if failures else 1, 1 if failures else 0))
sys.exit(1 if failures else 0)
