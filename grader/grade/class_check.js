// Measures class.html where it is shown (headless Chromium, class_in_browser.cmake puts
// this script into a copy of the page after grader/imgdiff/report_check.js, whose
// measurements of the Japanese glyphs it extends): whether the score histogram is drawn,
// and which tables are wider than the page. Runs after report_check.js's own 'load'.
(function () {
  'use strict';
  window.addEventListener('load', function () {
    var pre = document.getElementById('browser-check');
    var out = pre ? JSON.parse(pre.textContent) : {};
    var page = document.documentElement.clientWidth;
    var chart = document.querySelector('svg.chart');
    var box = chart && chart.getBoundingClientRect();
    out.histogramWidth = box ? Math.round(box.width) : 0;
    out.histogramHeight = box ? Math.round(box.height) : 0;
    out.histogramBarsDrawn = 0;
    if (chart) {
      chart.querySelectorAll('rect.bar').forEach(function (r) {
        var b = r.getBoundingClientRect();
        if (b.height >= 1 && b.width >= 1 && b.right <= page + 0.5) out.histogramBarsDrawn++;
      });
    }
    out.tableCount = 0;
    out.tablesWiderThanPage = [];
    document.querySelectorAll('table').forEach(function (t, i) {
      out.tableCount++;
      var b = t.getBoundingClientRect();
      if (b.right > page + 0.5) out.tablesWiderThanPage.push(i + ': ' + Math.round(b.width) + ' px');
    });
    out.scrollWidth = document.documentElement.scrollWidth;
    if (!pre) {
      pre = document.createElement('pre');
      pre.id = 'browser-check';
      document.body.appendChild(pre);
    }
    pre.textContent = JSON.stringify(out);
  });
})();
