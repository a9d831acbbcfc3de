#!/usr/bin/env python3
"""Real mouse-wheel input on a sixdof report page in headless Chromium.

Drives the browser over the DevTools protocol on a pipe (--remote-debugging-
pipe: fd 3 in, fd 4 out, NUL-separated JSON; no port, no extra package) and
sends trusted wheel events with Input.dispatchMouseEvent, which scroll the
page as a person's wheel does (a script's synthetic WheelEvent never
scrolls). Prints what it measured, one GROUP.KEY=JSON per line:
  plain:   wheel over the first plot, no modifier: scroll_before/after, the
           plot's viewBox before/after
  ctrl:    Ctrl + wheel (zoom in) over a plot: scroll before/after, viewBox
  out:     20 Ctrl + wheel zoom-outs: the viewBox (must be the whole plot)
  clicked: a click on the plot, then a plain wheel: viewBox, scroll
  errors:  the page's error count
Usage: wheel_cdp.py CHROMIUM PAGE.html PROFILE_DIR
"""
import json, os, select, subprocess, sys, time

chromium, page, profile = sys.argv[1:4]
r3, w3 = os.pipe()  # the browser reads commands on its fd 3
r4, w4 = os.pipe()  # and writes answers on its fd 4


def child_fds():
    os.dup2(r3, 3)
    os.dup2(w4, 4)


proc = subprocess.Popen([chromium, '--headless', '--no-sandbox', '--disable-gpu', '--no-first-run',
                         '--disable-background-networking', '--disable-component-update', '--disable-sync',
                         '--remote-debugging-pipe', '--user-data-dir=' + profile, '--window-size=1200,900',
                         'about:blank'],
                        pass_fds=(3, 4), preexec_fn=child_fds, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
os.close(r3)
os.close(w4)
buf = b''
next_id = 0
session = None


def send(method, params=None):
    global next_id
    next_id += 1
    msg = {'id': next_id, 'method': method, 'params': params or {}}
    if session:
        msg['sessionId'] = session
    os.write(w3, json.dumps(msg).encode() + b'\0')
    return next_id


def wait(want_id=None, event=None, timeout_s=30.0):
    global buf
    deadline = time.time() + timeout_s
    while time.time() < deadline:
        while b'\0' in buf:
            raw, buf = buf.split(b'\0', 1)
            m = json.loads(raw)
            if (want_id is not None and m.get('id') == want_id) or (event and m.get('method') == event):
                return m
        ready, _, _ = select.select([r4], [], [], 0.5)
        if ready:
            chunk = os.read(r4, 1 << 20)
            if not chunk:
                raise RuntimeError('browser closed the pipe')
            buf += chunk
    raise TimeoutError(event or str(want_id))


def call(method, params=None):
    m = wait(send(method, params))
    if 'error' in m:
        raise RuntimeError(method + ': ' + json.dumps(m['error']))
    return m['result']


def js(expr):
    return call('Runtime.evaluate', {'expression': expr, 'returnByValue': True})['result'].get('value')


def settle():
    """Scrolling is asynchronous: wait until scrollY stops changing."""
    last, same = None, 0
    for _ in range(40):
        y = js('window.scrollY')
        same = same + 1 if y == last else 0
        if same >= 3:
            return y
        last = y
        time.sleep(0.05)
    return last


try:
    target = [t for t in call('Target.getTargets')['targetInfos'] if t['type'] == 'page'][0]
    session = call('Target.attachToTarget', {'targetId': target['targetId'], 'flatten': True})['sessionId']
    call('Page.enable')
    call('Page.navigate', {'url': 'file://' + os.path.abspath(page)})
    wait(event='Page.loadEventFired')
    box = "document.querySelector('svg.plot svg.area').getAttribute('viewBox')"
    # The first plot's centre, in viewport coordinates.
    def centre():
        return js("(function(){var r=document.querySelector('svg.plot rect.frame').getBoundingClientRect();"
                  "return [r.left+r.width/2, r.top+r.height/2];})()")

    def wheel(dy, modifiers=0):
        x, y = centre()
        if not 0 < y < js('window.innerHeight'):
            raise RuntimeError('the plot is out of the window (y = %s): the wheel would miss it' % y)
        call('Input.dispatchMouseEvent', {'type': 'mouseMoved', 'x': x, 'y': y})
        call('Input.dispatchMouseEvent', {'type': 'mouseWheel', 'x': x, 'y': y, 'deltaX': 0, 'deltaY': dy,
                                          'modifiers': modifiers})

    # The first plot a third of the way down the window, so the wheel lands
    # on it with room to scroll both ways.
    js("(function(){var r=document.querySelector('svg.plot').getBoundingClientRect();"
       "window.scrollTo(0, window.scrollY + r.top - window.innerHeight / 3);})()")
    out = {}
    before = {'scroll': settle(), 'box': js(box)}
    wheel(120)
    out['plain'] = {'scroll_before': before['scroll'], 'scroll_after': settle(), 'box_before': before['box'],
                    'box_after': js(box)}
    s0 = settle()
    wheel(-120, modifiers=2)  # Ctrl
    out['ctrl'] = {'scroll_before': s0, 'scroll_after': settle(), 'box': js(box)}
    for _ in range(20):
        wheel(120, modifiers=2)
    out['out'] = {'box': js(box)}
    x, y = centre()
    for kind in ('mousePressed', 'mouseReleased'):
        call('Input.dispatchMouseEvent', {'type': kind, 'x': x, 'y': y, 'button': 'left', 'clickCount': 1})
    s1 = settle()
    wheel(-120)
    out['clicked'] = {'scroll_before': s1, 'scroll_after': settle(), 'box': js(box),
                      'active': js("document.querySelector('svg.plot').classList.contains('active')")}
    out['errors'] = js("Number(document.getElementById('js-errors').getAttribute('data-count'))")
    for group, values in out.items():
        if isinstance(values, dict):
            for k, v in values.items():
                print('%s.%s=%s' % (group, k, json.dumps(v)))
        else:
            print('%s=%s' % (group, json.dumps(values)))
finally:
    proc.kill()
    proc.wait()
