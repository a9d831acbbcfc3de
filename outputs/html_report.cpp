#include "outputs/html_report.hpp"

#include <algorithm>
#include <cctype>
#include <functional>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "outputs/nesc_csv_writer.hpp"

namespace sixdof::report {

namespace {

// Outer plot geometry [px of the SVG user space]; the inner area holds the data.
constexpr int kWidth = 660, kHeight = 250;
constexpr int kLeft = 78, kTop = 12, kRight = 12, kBottom = 34;
constexpr int kAreaW = kWidth - kLeft - kRight, kAreaH = kHeight - kTop - kBottom;
constexpr double kGrid = 10000.0;  // data coordinates are integers 0..kGrid

std::string esc(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string anchor(const std::string& id) {
  std::string o;
  for (char c : id) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return o;
}

std::string num(double v) {  // attribute values: full precision, round-trip
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string short_num(double v) {
  if (std::isnan(v)) return "-";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(hi >= lo); }
  // A range of nonzero width: a constant signal gets +-1 (or +-1e-3 of its
  // magnitude if larger), and 3 % padding keeps lines off the frame.
  void finish() {
    if (empty()) {
      lo = 0.0;
      hi = 1.0;
      return;
    }
    const double w = hi - lo;
    if (!(w > 1e-12 * std::max(std::abs(lo), std::abs(hi)))) {
      const double pad = std::max(1.0, 1e-3 * std::abs(lo));
      lo -= pad;
      hi += pad;
      return;
    }
    lo -= 0.03 * w;
    hi += 0.03 * w;
  }
};

struct Mapper {
  Range x, y;
  long u(double v) const { return std::lround((v - x.lo) / (x.hi - x.lo) * kGrid); }
  long v(double val) const { return std::lround((1.0 - (val - y.lo) / (y.hi - y.lo)) * kGrid); }
};

// One path per line: "M x y" then relative steps "dx dy" between the
// rounded grid points (about 30 % shorter than absolute pairs, and exact:
// the steps are differences of already-rounded coordinates). A non-finite
// sample starts a new subpath.
void polyline(std::ostringstream& o, const Line& l, const Mapper& m) {
  const std::vector<std::size_t> keep = decimate_min_max(l.x, l.y, kPlotBuckets);
  std::string d;
  bool pen_down = false, first_step = false;
  long px = 0, py = 0;
  for (std::size_t i : keep) {
    if (!std::isfinite(l.y[i]) || !std::isfinite(l.x[i])) {
      pen_down = false;
      continue;
    }
    const long u = m.u(l.x[i]), v = m.v(l.y[i]);
    if (!pen_down) {
      d += 'M';
      d += std::to_string(u);
      d += ' ';
      d += std::to_string(v);
      pen_down = true;
      first_step = true;
    } else {
      if (first_step) d += "l";  // only before a step: a bare "l" is a path syntax error
      first_step = false;
      d += std::to_string(u - px);
      if (v - py >= 0) d += ' ';  // a minus sign separates by itself
      d += std::to_string(v - py);
      d += ' ';
    }
    px = u;
    py = v;
  }
  if (d.empty()) return;
  o << "<path class=\"ln\" d=\"" << d << "\" stroke=\"" << esc(l.color) << "\" stroke-width=\"" << l.width << "\""
    << (l.dash.empty() ? "" : " stroke-dasharray=\"" + esc(l.dash) + "\"") << "/>";
}

void band(std::ostringstream& o, const Band& b, const Mapper& m) {
  const std::vector<std::size_t> lo = decimate_min_max(b.x, b.low, kPlotBuckets);
  const std::vector<std::size_t> hi = decimate_min_max(b.x, b.high, kPlotBuckets);
  std::string pts;
  for (std::size_t i : hi)
    if (std::isfinite(b.high[i])) pts += std::to_string(m.u(b.x[i])) + "," + std::to_string(m.v(b.high[i])) + " ";
  for (auto it = lo.rbegin(); it != lo.rend(); ++it)
    if (std::isfinite(b.low[*it]))
      pts += std::to_string(m.u(b.x[*it])) + "," + std::to_string(m.v(b.low[*it])) + " ";
  if (!pts.empty())
    o << "<polygon class=\"band\" points=\"" << pts << "\" fill=\"" << esc(b.color) << "\" fill-opacity=\"0.28\"/>";
}

void render_plot(std::ostringstream& o, const Plot& linear) {
  // A log plot is drawn as the linear plot of log10 |y|; the script labels
  // its ticks as powers of ten.
  Plot logged;
  const bool log_y = linear.log_floor > 0;
  if (log_y) {
    logged = linear;
    logged.bands.clear();
    for (Line& l : logged.lines)
      for (double& v : l.y)
        if (std::isfinite(v)) v = std::log10(std::max(std::abs(v), linear.log_floor));
  }
  const Plot& p = log_y ? logged : linear;
  Mapper m;
  for (const Line& l : p.lines)
    for (std::size_t i = 0; i < l.x.size() && i < l.y.size(); ++i)
      if (std::isfinite(l.y[i])) {
        m.x.add(l.x[i]);
        m.y.add(l.y[i]);
      }
  for (const Band& b : p.bands)
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      if (std::isfinite(b.low[i]) || std::isfinite(b.high[i])) m.x.add(b.x[i]);
      m.y.add(b.low[i]);
      m.y.add(b.high[i]);
    }
  // The time axis is not padded: lines start and end at the frame.
  if (m.x.empty() || !(m.x.hi > m.x.lo)) m.x.finish();
  m.y.finish();
  o << "<figure class=\"fig\"><figcaption>" << esc(p.title) << "</figcaption>"
    << "<svg class=\"plot\" viewBox=\"0 0 " << kWidth << ' ' << kHeight << "\" data-x0=\"" << num(m.x.lo)
    << "\" data-x1=\"" << num(m.x.hi) << "\" data-y0=\"" << num(m.y.lo) << "\" data-y1=\"" << num(m.y.hi)
    << "\" data-xlabel=\"" << esc(p.x_label) << "\" data-ylabel=\"" << esc(p.y_label) << "\""
    << (log_y ? " data-ylog=\"1\"" : "") << ">"
    << "<rect class=\"frame\" x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kAreaW << "\" height=\""
    << kAreaH << "\"/><g class=\"axes\"></g>"
    << "<svg class=\"area\" x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kAreaW << "\" height=\""
    << kAreaH << "\" viewBox=\"0 0 10000 10000\" preserveAspectRatio=\"none\">";
  for (const Band& b : p.bands) band(o, b, m);
  for (const Line& l : p.lines) polyline(o, l, m);
  o << "</svg></svg><div class=\"legend\">";
  for (const Band& b : p.bands)
    o << "<span><i class=\"sw\" style=\"background:" << esc(b.color) << "\"></i>" << esc(b.label) << "</span>";
  for (const Line& l : p.lines)
    o << "<span><svg class=\"sw\" width=\"24\" height=\"8\"><line x1=\"0\" y1=\"4\" x2=\"24\" y2=\"4\" stroke=\""
      << esc(l.color) << "\" stroke-width=\"2\"" << (l.dash.empty() ? "" : " stroke-dasharray=\"" + esc(l.dash) + "\"")
      << "/></svg>" << esc(l.label) << "</span>";
  o << "</div></figure>\n";
}

void render_bars(std::ostringstream& o, const Bars& b) {
  const int label_w = 230, bar_w = 380, row_h = 10 + 9 * static_cast<int>(b.groups.size()), top = 8, axis_h = 26;
  const int width = label_w + bar_w + 70, height = top + row_h * static_cast<int>(b.labels.size()) + axis_h;
  auto xpix = [&](double v) { return label_w + std::clamp(v, 0.0, 1.0) * bar_w; };
  o << "<figure class=\"fig\"><figcaption>" << esc(b.title) << "</figcaption><svg class=\"bars\" viewBox=\"0 0 "
    << width << ' ' << height << "\">";
  for (int k = 0; k <= 4; ++k) {
    const double x = xpix(k / 4.0);
    o << "<line class=\"grid\" x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\""
      << height - axis_h << "\"/><text class=\"tick\" x=\"" << x << "\" y=\"" << height - axis_h + 14
      << "\" text-anchor=\"middle\">" << k / 4.0 << "</text>";
  }
  for (std::size_t r = 0; r < b.labels.size(); ++r) {
    const int y0 = top + row_h * static_cast<int>(r);
    o << "<text class=\"lab\" x=\"" << label_w - 6 << "\" y=\"" << y0 + row_h / 2 + 4 << "\" text-anchor=\"end\">"
      << esc(b.labels[r]) << "</text>";
    for (std::size_t g = 0; g < b.groups.size(); ++g) {
      const BarGroup& grp = b.groups[g];
      const int y = y0 + 5 + 9 * static_cast<int>(g);
      const double v = r < grp.value.size() ? grp.value[r] : std::nan("");
      if (std::isfinite(v))
        o << "<rect class=\"bar\" x=\"" << label_w << "\" y=\"" << y << "\" width=\"" << xpix(v) - label_w
          << "\" height=\"7\" fill=\"" << esc(grp.color) << "\"><title>" << esc(grp.name) << " = " << short_num(v)
          << " [" << short_num(grp.low[r]) << ", " << short_num(grp.high[r]) << "]</title></rect>";
      if (r < grp.low.size() && std::isfinite(grp.low[r]) && std::isfinite(grp.high[r]))
        o << "<line class=\"ci\" x1=\"" << xpix(grp.low[r]) << "\" y1=\"" << y + 3.5 << "\" x2=\""
          << xpix(grp.high[r]) << "\" y2=\"" << y + 3.5 << "\"/>";
      o << "<text class=\"val\" x=\"" << label_w + bar_w + 6 << "\" y=\"" << y + 7 << "\">" << short_num(v)
        << "</text>";
    }
  }
  o << "</svg><div class=\"legend\">";
  for (const BarGroup& g : b.groups)
    o << "<span><i class=\"sw\" style=\"background:" << esc(g.color) << "\"></i>" << esc(g.name) << "</span>";
  o << "<span>whiskers: 95 % bootstrap interval</span></div>";
  if (!b.note.empty()) o << "<p class=\"note\">" << esc(b.note) << "</p>";
  o << "</figure>\n";
}

void render_table(std::ostringstream& o, const Table& t) {
  o << "<table>";
  if (!t.caption.empty()) o << "<caption>" << esc(t.caption) << "</caption>";
  o << "<tr>";
  for (const std::string& h : t.header) o << "<th>" << esc(h) << "</th>";
  o << "</tr>";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string cls = r < t.row_class.size() ? t.row_class[r] : std::string();
    const std::string link = r < t.row_link.size() ? t.row_link[r] : std::string();
    o << (cls.empty() ? "<tr>" : "<tr class=\"" + esc(cls) + "\">");
    for (std::size_t c = 0; c < t.rows[r].size(); ++c) {
      if (c == 0 && !link.empty())
        o << "<td><a href=\"#" << anchor(link) << "\">" << esc(t.rows[r][c]) << "</a></td>";
      else
        o << "<td>" << esc(t.rows[r][c]) << "</td>";
    }
    o << "</tr>";
  }
  o << "</table>\n";
}

// Our own script (no library): axes from the current view, wheel zoom, drag
// pan, double-click reset; errors go into #js-errors.
constexpr const char* kScript = R"JS(
(function () {
  var errBox = document.getElementById('js-errors');
  function report(msg) {
    errBox.textContent += msg + '\n';
    errBox.setAttribute('data-count', String(Number(errBox.getAttribute('data-count')) + 1));
    errBox.style.display = 'block';
  }
  window.onerror = function (m, src, line, col) { report('error: ' + m + ' (line ' + line + ':' + col + ')'); };
  window.addEventListener('unhandledrejection', function (e) { report('unhandled rejection: ' + e.reason); });
  var origError = console.error;
  console.error = function () { report('console.error: ' + Array.prototype.join.call(arguments, ' ')); origError.apply(console, arguments); };
  var NS = 'http://www.w3.org/2000/svg';
  function el(name, attrs, text) {
    var e = document.createElementNS(NS, name);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function ticks(lo, hi, count) {
    var raw = (hi - lo) / count, mag = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / mag;
    var step = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag, out = [];
    for (var v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return { values: out, step: step };
  }
  // One format per axis: exponential when the ticks are tiny or huge, else
  // fixed with as many decimals as the step needs.
  function labeller(t) {
    var big = 0;
    t.values.forEach(function (v) { big = Math.max(big, Math.abs(v)); });
    var expo = big >= 1e6 || big < 1e-3;
    // Mantissa digits: as many as the step has below the largest tick's
    // leading digit (1.5e-5 and 1.0e-5 for a step of 5e-6, not 2e-5 twice).
    var digits = Math.max(0, Math.min(6, Math.floor(Math.log10(big) + 1e-9) - Math.floor(Math.log10(t.step) + 1e-9)));
    var decimals = Math.max(0, Math.min(10, -Math.floor(Math.log10(t.step) + 1e-9)));
    return function (v) { return v === 0 ? '0' : expo ? v.toExponential(digits) : v.toFixed(decimals); };
  }
  var G = 10000, L = 78, T = 12, W = 570, H = 204, MINV = +document.body.dataset.minView;
  function setup(svg) {
    var x0 = +svg.dataset.x0, x1 = +svg.dataset.x1, y0 = +svg.dataset.y0, y1 = +svg.dataset.y1;
    // The frame rectangle gives the plot area on screen (a nested svg's own
    // bounding box is that of its content, which grows when zoomed in).
    var area = svg.querySelector('svg.area'), axes = svg.querySelector('g.axes'), frame = svg.querySelector('rect.frame');
    var vb = [0, 0, G, G];
    function draw() {
      area.setAttribute('viewBox', vb.join(' '));
      while (axes.firstChild) axes.removeChild(axes.firstChild);
      var xa = x0 + vb[0] / G * (x1 - x0), xb = x0 + (vb[0] + vb[2]) / G * (x1 - x0);
      var yb = y1 - vb[1] / G * (y1 - y0), ya = y1 - (vb[1] + vb[3]) / G * (y1 - y0);
      var tx = ticks(xa, xb, 7), ty = ticks(ya, yb, 5), lx = labeller(tx), ly = labeller(ty);
      if (svg.dataset.ylog) {
        // y is log10 |value|: whole decades when the view spans two or more,
        // else the linear ticks of the exponent, labelled as values.
        if (yb - ya >= 2) {
          var st = Math.ceil((yb - ya) / 5), vals = [];
          for (var e = Math.ceil(ya / st) * st; e <= yb + 1e-9; e += st) vals.push(e);
          ty = { values: vals, step: st };
          ly = function (v) { return '1e' + Math.round(v); };
        } else {
          ly = function (v) { return Math.pow(10, v).toPrecision(2); };
        }
      }
      tx.values.forEach(function (v) {
        var px = L + (v - xa) / (xb - xa) * W;
        axes.appendChild(el('line', { 'class': 'grid', x1: px, x2: px, y1: T, y2: T + H }));
        axes.appendChild(el('text', { 'class': 'tick', x: px, y: T + H + 14, 'text-anchor': 'middle' }, lx(v)));
      });
      ty.values.forEach(function (v) {
        var py = T + (yb - v) / (yb - ya) * H;
        axes.appendChild(el('line', { 'class': 'grid', x1: L, x2: L + W, y1: py, y2: py }));
        axes.appendChild(el('text', { 'class': 'tick', x: L - 5, y: py + 4, 'text-anchor': 'end' }, ly(v)));
      });
      axes.appendChild(el('text', { 'class': 'axlab', x: L + W / 2, y: T + H + 30, 'text-anchor': 'middle' }, svg.dataset.xlabel));
      axes.appendChild(el('text', { 'class': 'axlab', x: 12, y: T + H / 2, 'text-anchor': 'middle', transform: 'rotate(-90 12 ' + (T + H / 2) + ')' }, svg.dataset.ylabel));
    }
    function frac(ev) {
      var r = frame.getBoundingClientRect();
      return [Math.min(1, Math.max(0, (ev.clientX - r.left) / r.width)), Math.min(1, Math.max(0, (ev.clientY - r.top) / r.height))];
    }
    // The view stays inside the data: at most the whole plot, at least
    // MINV of it, and never shifted past an edge.
    function clamp() {
      for (var k = 2; k < 4; ++k) vb[k] = Math.min(G, Math.max(G * MINV, vb[k]));
      vb[0] = Math.min(G - vb[2], Math.max(0, vb[0]));
      vb[1] = Math.min(G - vb[3], Math.max(0, vb[1]));
    }
    var fig = svg.parentNode, hint = null, hintTimer = 0;
    function showHint() {
      if (!hint) { hint = document.createElement('div'); hint.className = 'hint'; hint.textContent = 'Ctrl + wheel or click to zoom'; fig.appendChild(hint); }
      hint.style.opacity = '1';
      clearTimeout(hintTimer);
      hintTimer = setTimeout(function () { hint.style.opacity = '0'; }, 1200);
    }
    function activate(on) {
      if (on && active && active !== svg) active.dispatchEvent(new Event('deactivate'));
      active = on ? svg : (active === svg ? null : active);
      svg.classList.toggle('active', on);
    }
    svg.addEventListener('deactivate', function () { activate(false); });
    // Plain wheel over an inactive plot: not ours, the page scrolls.
    svg.addEventListener('wheel', function (ev) {
      if (!(ev.ctrlKey || ev.metaKey || active === svg)) { showHint(); return; }
      ev.preventDefault();
      var f = frac(ev), k = ev.deltaY > 0 ? 1.25 : 0.8;
      var nw = Math.min(G, Math.max(G * MINV, vb[2] * k)), nh = ev.shiftKey ? vb[3] : Math.min(G, Math.max(G * MINV, vb[3] * k));
      vb = [vb[0] + f[0] * (vb[2] - nw), vb[1] + f[1] * (vb[3] - nh), nw, nh];
      clamp();
      draw();
    }, { passive: false });
    var drag = null;
    svg.addEventListener('mousedown', function (ev) { drag = [ev.clientX, ev.clientY, vb[0], vb[1], false]; ev.preventDefault(); });
    window.addEventListener('mouseup', function (ev) {
      // A press and release without moving is a click: it arms the wheel.
      if (drag && !drag[4] && svg.contains(ev.target)) activate(true);
      drag = null;
    });
    window.addEventListener('mousemove', function (ev) {
      if (!drag) return;
      if (ev.clientX !== drag[0] || ev.clientY !== drag[1]) drag[4] = true;
      var r = frame.getBoundingClientRect();
      vb[0] = drag[2] - (ev.clientX - drag[0]) / r.width * vb[2];
      vb[1] = drag[3] - (ev.clientY - drag[1]) / r.height * vb[3];
      clamp();
      draw();
    });
    svg.addEventListener('mouseleave', function () { if (!drag) activate(false); });
    svg.addEventListener('dblclick', function () { vb = [0, 0, G, G]; draw(); });
    draw();
    if (area.querySelector('path, polygon')) svg.setAttribute('data-rendered', '1');
    else svg.setAttribute('data-rendered', 'empty');
  }
  var active = null;
  window.addEventListener('keydown', function (ev) { if (ev.key === 'Escape' && active) active.dispatchEvent(new Event('deactivate')); });
  var plots = document.querySelectorAll('svg.plot');
  for (var i = 0; i < plots.length; ++i) setup(plots[i]);
  var bars = document.querySelectorAll('svg.bars');
  for (var j = 0; j < bars.length; ++j) bars[j].setAttribute('data-rendered', bars[j].querySelector('rect.bar') ? '1' : 'empty');
  document.body.setAttribute('data-plots', String(plots.length + bars.length));
  // index.html#selftest: drive the first plot's zoom, pan and reset with
  // synthetic events and record the outcome (for the browser test).
  if (location.hash === '#selftest' && plots.length) {
    var p = plots[0], a = p.querySelector('svg.area'), r = p.querySelector('rect.frame').getBoundingClientRect(), steps = [];
    // Mouse coordinates are whole pixels: the expected views follow from them.
    var cx = Math.round(r.left + r.width / 2), cy = Math.round(r.top + r.height / 2), dx = Math.round(r.width / 10);
    var fx = (cx - r.left) / r.width, fy = (cy - r.top) / r.height;
    var at = { clientX: cx, clientY: cy, bubbles: true, cancelable: true };
    function box() { return a.getAttribute('viewBox').split(' ').map(Number); }
    function near(b, want) { return b.every(function (v, i) { return Math.abs(v - want[i]) < 1e-6 * G; }); }
    function tickText() { return Array.prototype.map.call(p.querySelectorAll('text.tick'), function (t) { return t.textContent; }).join('|'); }
    var before = tickText();
    var plain = new WheelEvent('wheel', Object.assign({ deltaY: -100 }, at));
    p.dispatchEvent(plain);  // no modifier, not armed: the page's, not the plot's
    steps.push(!plain.defaultPrevented && near(box(), [0, 0, G, G]) ? 'scrolls' : 'scrolls-failed:' + box());
    p.dispatchEvent(new WheelEvent('wheel', Object.assign({ deltaY: -100, ctrlKey: true }, at)));  // zoom in by 1/0.8 at the cursor
    steps.push(near(box(), [fx * 2000, fy * 2000, 8000, 8000]) ? 'zoom' : 'zoom-failed:' + box());
    steps.push(tickText() !== before ? 'axes' : 'axes-failed');
    p.dispatchEvent(new MouseEvent('mousedown', at));  // drag right by about a tenth of the width
    window.dispatchEvent(new MouseEvent('mousemove', Object.assign({}, at, { clientX: cx + dx })));
    window.dispatchEvent(new MouseEvent('mouseup', at));
    var px = Math.max(0, fx * 2000 - dx / r.width * 8000);
    steps.push(near(box(), [px, fy * 2000, 8000, 8000]) ? 'pan' : 'pan-failed:' + box());
    for (var n = 0; n < 8; ++n) p.dispatchEvent(new WheelEvent('wheel', Object.assign({ deltaY: 100, ctrlKey: true }, at)));
    steps.push(near(box(), [0, 0, G, G]) ? 'bounded' : 'bounded-failed:' + box());
    for (var m = 0; m < 60; ++m) p.dispatchEvent(new WheelEvent('wheel', Object.assign({ deltaY: -100, metaKey: true }, at)));
    var b2 = box();
    steps.push(Math.abs(b2[2] - G * MINV) < 1e-6 * G && b2[0] >= 0 && b2[0] + b2[2] <= G ? 'narrowest' : 'narrowest-failed:' + b2);
    p.dispatchEvent(new MouseEvent('dblclick', at));
    steps.push(near(box(), [0, 0, G, G]) ? 'reset' : 'reset-failed:' + box());
    document.body.setAttribute('data-selftest', steps.join(' '));
  }
})();
)JS";

constexpr const char* kStyle = R"CSS(
body{font:14px/1.45 system-ui,-apple-system,"Segoe UI",sans-serif;margin:0 auto;padding:0 28px 48px;color:#1d1d1f;max-width:1400px;background:#fff}
h1{font-size:24px;margin:22px 0 6px}h2{font-size:18px;border-top:1px solid #c8c8c8;padding-top:12px;margin-top:34px}
h2 .sub{font-weight:400;color:#555;font-size:15px}
nav{font-size:12px;margin:8px 0 4px;line-height:1.8}nav a{margin-right:9px;white-space:nowrap;color:#2a5d8f}
.figs{display:grid;grid-template-columns:repeat(auto-fill,minmax(560px,1fr));gap:14px 22px;margin:10px 0}
.fig{margin:0;position:relative}.fig figcaption{font-weight:600;font-size:13px;margin-bottom:2px}
svg.plot,svg.bars{width:100%;height:auto;user-select:none;background:#fff}
svg.plot{cursor:grab;border-radius:2px}svg.plot.active{outline:2px solid #4e79a7;outline-offset:1px}
.hint{position:absolute;top:26px;right:18px;background:rgba(30,30,30,.78);color:#fff;font-size:11px;padding:3px 7px;border-radius:3px;opacity:0;transition:opacity .3s;pointer-events:none}
rect.frame{fill:none;stroke:#999}line.grid{stroke:#ececec}text.tick,text.val{font-size:10px;fill:#444}
text.axlab{font-size:11px;fill:#333}text.lab{font-size:11px}line.ci{stroke:#000;stroke-width:1.2}
path.ln{fill:none;vector-effect:non-scaling-stroke;stroke-linejoin:round}
.legend{font-size:11px;color:#333}.legend span{margin-right:12px;white-space:nowrap;display:inline-block}
svg.sw{vertical-align:middle;margin-right:3px}i.sw{display:inline-block;width:16px;height:9px;vertical-align:middle;margin-right:3px;opacity:.6}
table{border-collapse:collapse;margin:10px 0;font-size:12px;font-variant-numeric:tabular-nums}
td,th{border-bottom:1px solid #e0e0e0;padding:3px 9px;text-align:left;vertical-align:top}
td:first-child{white-space:nowrap}
th{border-bottom:2px solid #999;background:#f6f6f6;font-weight:600}
tr.outside td{background:#fdecea}tr.baseline td{background:#eef4fa;font-weight:600}tr.failed td{color:#b00}
caption{text-align:left;font-weight:600;padding:4px 0;font-size:13px}
#js-errors{display:none;color:#b00;border:1px solid #b00;padding:6px}
.note{font-size:12px;color:#555;margin:4px 0}
)CSS";

}  // namespace

std::vector<std::size_t> decimate_min_max(const std::vector<double>& x, const std::vector<double>& y, int buckets) {
  const std::size_t n = std::min(x.size(), y.size());
  std::vector<std::size_t> keep;
  if (n <= 2 * static_cast<std::size_t>(buckets) || buckets <= 0) {
    for (std::size_t i = 0; i < n; ++i) keep.push_back(i);
    return keep;
  }
  const double x0 = x.front(), span = x[n - 1] - x.front();
  std::size_t i = 0;
  while (i < n) {
    const auto b = span > 0 ? std::min<long>(buckets - 1, static_cast<long>((x[i] - x0) / span * buckets)) : 0;
    std::size_t lo = i, hi = i, j = i;
    std::vector<std::size_t> gaps;
    for (; j < n; ++j) {
      const auto bj = span > 0 ? std::min<long>(buckets - 1, static_cast<long>((x[j] - x0) / span * buckets)) : 0;
      if (bj != b) break;
      if (!std::isfinite(y[j])) {
        gaps.push_back(j);
        continue;
      }
      if (!std::isfinite(y[lo]) || y[j] < y[lo]) lo = j;
      if (!std::isfinite(y[hi]) || y[j] > y[hi]) hi = j;
    }
    std::vector<std::size_t> bucket{lo, hi};
    bucket.insert(bucket.end(), gaps.begin(), gaps.end());
    std::sort(bucket.begin(), bucket.end());
    bucket.erase(std::unique(bucket.begin(), bucket.end()), bucket.end());
    keep.insert(keep.end(), bucket.begin(), bucket.end());
    i = j;
  }
  return keep;
}

namespace {
// Tableau 10 (Tableau's 2016 default palette), in its order.
constexpr const char* kTableau10[kSeriesColors] = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                                                   "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};
constexpr const char* kDashes[kSeriesDashes] = {"", "6 3", "2 2", "8 3 2 3"};
}  // namespace

std::string series_color(std::size_t k) { return kTableau10[k % kSeriesColors]; }
std::string series_dash(std::size_t k) { return kDashes[(k / kSeriesColors) % kSeriesDashes]; }

std::string sim_color(const std::string& sim) {
  std::size_t k = 0;
  try {
    k = static_cast<std::size_t>(std::max(0, std::stoi(sim) - 1));
  } catch (...) {
    k = std::hash<std::string>{}(sim);
  }
  return series_color(k);
}

std::string format_number(double v, int significant) {
  if (std::isnan(v)) return "";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

std::string render_html(const Report& report) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << esc(report.title)
    << "</title><style>" << kStyle << "</style></head><body data-min-view=\"" << num(kMinViewFraction)
    << "\">\n<h1>" << esc(report.title) << "</h1>\n"
    << "<pre id=\"js-errors\" data-count=\"0\"></pre>\n";
  for (const Paragraph& p : report.intro) o << "<p>" << esc(p.text) << "</p>\n";
  o << "<p class=\"note\">Plots: Ctrl (\u2318) + wheel zooms around the cursor, or click a plot and use the wheel "
       "(shift: time axis only); drag pans; double-click resets. Elsewhere the wheel scrolls the page.</p>\n<nav>";
  for (const Section& s : report.sections) o << "<a href=\"#" << anchor(s.id) << "\">" << esc(s.id) << "</a> ";
  o << "</nav>\n";
  for (const Section& s : report.sections) {
    o << "<section class=\"case\" id=\"" << anchor(s.id) << "\"><h2>" << esc(s.title) << "</h2>\n";
    bool in_figs = false;
    for (const Block& b : s.blocks) {
      const bool fig = std::holds_alternative<Plot>(b) || std::holds_alternative<Bars>(b);
      if (fig && !in_figs) o << "<div class=\"figs\">";
      if (!fig && in_figs) o << "</div>";
      in_figs = fig;
      if (const auto* p = std::get_if<Paragraph>(&b)) o << (p->note ? "<p class=\"note\">" : "<p>") << esc(p->text) << "</p>\n";
      else if (const auto* t = std::get_if<Table>(&b)) render_table(o, *t);
      else if (const auto* pl = std::get_if<Plot>(&b)) render_plot(o, *pl);
      else if (const auto* br = std::get_if<Bars>(&b)) render_bars(o, *br);
    }
    if (in_figs) o << "</div>";
    o << "</section>\n";
  }
  o << "<script>" << kScript << "</script>\n</body></html>\n";
  return o.str();
}

void write_html_report(const std::filesystem::path& file, const Report& report) {
  const std::string html = render_html(report);
  io::write_file_atomically(file, html.data(), html.size(), "write_html_report");
}

}  // namespace sixdof::report
