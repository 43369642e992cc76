// Measures the report's layout where it is shown (headless Chromium, report_in_browser.cmake
// puts this script into a copy of the page) and writes what it found, as JSON, into
// <pre id="browser-check">. Every test's feedback is opened first.
(function () {
  'use strict';
  var tofuCodes = [0x10fffd, 0x10fffc]; // private use: no font draws them, every font's "no glyph"

  // A fingerprint of how the font draws the text.
  function ink(font, text) {
    var canvas = document.createElement('canvas');
    canvas.width = 96;
    canvas.height = 64;
    var g = canvas.getContext('2d');
    g.font = font;
    g.fillStyle = '#000';
    g.fillText(text, 4, 48);
    var data = g.getImageData(0, 0, canvas.width, canvas.height).data, hash = 0;
    for (var i = 3; i < data.length; i += 4)
      hash = (hash * 31 + data[i] * (i + 1)) % 1000000007;
    return hash;
  }

  function fonts(out) {
    // The characters to check: those of Japanese text (lang="ja") and any kana or kanji,
    // with the font-family list of the element that shows them.
    var cjk = /[\u3000-\u30ff\u3400-\u9fff\uff00-\uffef]/u;
    var byFamily = {};
    var walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (var node = walker.nextNode(); node; node = walker.nextNode()) {
      var el = node.parentElement;
      if (!el || el.id === 'browser-check' || el.closest('script, style')) continue;
      var inJa = !!el.closest('[lang="ja"]');
      var family = getComputedStyle(el).fontFamily;
      for (var ch of node.data) {
        if (ch.codePointAt(0) < 0x80 || /\s/.test(ch) || !(inJa || cjk.test(ch))) continue;
        (byFamily[family] = byFamily[family] || {})[ch] = true;
      }
    }
    out.checkedChars = 0;
    out.missingGlyphs = [];
    out.tofuStable = true;
    Object.keys(byFamily).forEach(function (family) {
      var font = '40px ' + family;
      var tofu = ink(font, String.fromCodePoint(tofuCodes[0]));
      out.tofuStable = out.tofuStable && ink(font, String.fromCodePoint(tofuCodes[1])) === tofu;
      Object.keys(byFamily[family]).forEach(function (ch) {
        out.checkedChars++;
        if (ink(font, ch) === tofu && out.missingGlyphs.length < 20)
          out.missingGlyphs.push('U+' + ch.codePointAt(0).toString(16).toUpperCase());
      });
    });
    // Which Japanese fonts of the page's list this machine has: a font is there when text
    // set in it, falling back to monospace or to serif, differs from either alone.
    var list = getComputedStyle(document.documentElement).getPropertyValue('--ja');
    out.jaFontsListed = [];
    out.jaFontsInstalled = [];
    var g = document.createElement('canvas').getContext('2d');
    var width = function (font) { g.font = font; return g.measureText('mmmmmmmmmmlli 日本語の文字').width; };
    list.split(',').map(function (f) { return f.trim(); }).filter(Boolean).forEach(function (f) {
      out.jaFontsListed.push(f.replace(/"/g, ''));
      if (width('72px ' + f + ', monospace') !== width('72px monospace') ||
          width('72px ' + f + ', serif') !== width('72px serif'))
        out.jaFontsInstalled.push(f.replace(/"/g, ''));
    });
  }

  function measure() {
    var out = {};
    document.querySelectorAll('details').forEach(function (d) { d.open = true; });
    var page = document.documentElement.clientWidth;
    out.pageWidth = page; // whole pixels, for CMake's integer arithmetic
    out.scrollWidth = document.documentElement.scrollWidth;
    var feedback = Array.prototype.slice.call(document.querySelectorAll('.feedback'));
    out.feedbackCount = feedback.length;
    out.feedbackMinWidth = feedback.length ? Infinity : 0;
    feedback.forEach(function (e) {
      out.feedbackMinWidth = Math.min(out.feedbackMinWidth, Math.floor(e.getBoundingClientRect().width));
    });
    out.sceneCount = 0;
    out.scenesOnOneRow = 0;
    out.scenesNotOnOneRow = [];
    document.querySelectorAll('section.scene').forEach(function (scene) {
      out.sceneCount++;
      var boxes = Array.prototype.slice.call(scene.querySelectorAll('.images figure')).slice(0, 3).map(
        function (f) { var m = f.querySelector('img, .noimage'); return m && m.getBoundingClientRect(); });
      var oneRow = boxes.length === 3 && boxes.every(function (b) {
        return b && b.width > 0 && Math.abs(b.top - boxes[0].top) < 2 && b.right <= page + 0.5;
      }) && boxes[0].right <= boxes[1].left && boxes[1].right <= boxes[2].left;
      if (oneRow) out.scenesOnOneRow++;
      else out.scenesNotOnOneRow.push(scene.id || String(out.sceneCount));
      if (out.sceneCount === 1 && boxes.length) out.firstSceneImageWidths = boxes.map(function (b) { return b && Math.round(b.width); });
    });
    out.zooms = document.querySelectorAll('.zooms').length;
    fonts(out);
    var pre = document.createElement('pre');
    pre.id = 'browser-check';
    pre.textContent = JSON.stringify(out);
    document.body.appendChild(pre);
  }
  window.addEventListener('load', measure);
})();
