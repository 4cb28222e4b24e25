// The player of mrdfs's HTML report (docs/html-report.md). It reads the
// animations from the page's JSON data (id "mrdfs-data") and draws each one's
// frames: the robots beside their vertices or on their edges, the device of
// the vertex hovered or clicked, the frame where the claim breaks, a lasso's
// loop. A synchronous execution, an asynchronous one (event by event) and a
// lasso (frames with "loop_from") are all just frames: nothing below depends
// on which. A Stage is one drawing of the instance with the frames of one
// execution; a Player is the controls, the timeline and one or two stages
// (nary-symmetry draws the two executions that differ side by side, stepped
// together).
(function () {
  'use strict';
  const SVG = 'http://www.w3.org/2000/svg';
  const COLOURS = ['#d62728', '#1f77b4', '#2ca02c', '#9467bd', '#ff7f0e',
                   '#17becf', '#e377c2', '#8c564b', '#bcbd22', '#7f7f7f'];
  const STEP_MS = 700;
  // The presentation properties an exported drawing takes from the page.
  const EXPORTED_STYLE = ['fill', 'stroke', 'stroke-width', 'stroke-dasharray', 'opacity', 'font-family',
                          'font-size', 'font-weight', 'text-anchor', 'dominant-baseline', 'paint-order'];

  function svgElement(name, attributes, parent) {
    const e = document.createElementNS(SVG, name);
    for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
    if (parent) parent.appendChild(e);
    return e;
  }

  function text(value) {
    return String(value).replace(/[&<>"]/g, c => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[c]));
  }

  class Stage {
    constructor(animation, run, figure) {
      this.animation = animation;
      this.frames = run.frames;
      this.loopFrom = run.loop_from;
      this.figure = figure;
      this.svg = figure.querySelector('svg.instance');
      this.radius = animation.layout.radius;
      this.marker = this.radius * 0.46;
      this.centres = animation.layout.vertices;
      this.paths = [];
      for (const path of this.svg.querySelectorAll('path.edge')) this.paths[Number(path.dataset.edge)] = path;
      this.lengths = this.paths.map(p => p.getTotalLength());
      this.gaps = this.animation.graph.ports.map((ports, v) => this.freeAngle(v, ports));
      this.drawPorts();
      this.drawRobots();
    }

    last() { return this.frames.length - 1; }
    // The frame this stage shows when the player is at frame f (a shorter
    // execution stays at its end).
    at(f) { return Math.min(f, this.last()); }
    successor(f) {
      if (f < this.last()) return f + 1;
      return this.loopFrom === null ? f : this.loopFrom;
    }

    // The point at `fraction` of edge `edge`'s path, measured from vertex `from`.
    pointOnEdge(edge, from, fraction) {
      const tail = this.animation.graph.edges[edge].tail;
      const s = from === tail ? fraction : 1 - fraction;
      const p = this.paths[edge].getPointAtLength(s * this.lengths[edge]);
      return [p.x, p.y];
    }

    // The middle of the widest angle between the edges at v, where the
    // robots standing there are drawn, away from the edges and port labels.
    freeAngle(v, ports) {
      const [cx, cy] = this.centres[v];
      const angles = ports.map(port => {
        const [x, y] = this.pointOnEdge(port.edge, v, Math.min(0.3, (this.radius + 4) / this.lengths[port.edge]));
        return Math.atan2(y - cy, x - cx);
      }).sort((a, b) => a - b);
      if (angles.length === 0) return {middle: -Math.PI / 2, width: 2 * Math.PI};
      let best = {middle: angles[0] + Math.PI, width: 2 * Math.PI};
      if (angles.length > 1) {
        best = {middle: 0, width: -1};
        angles.forEach((a, i) => {
          const b = i + 1 < angles.length ? angles[i + 1] : angles[0] + 2 * Math.PI;
          if (b - a > best.width) best = {middle: (a + b) / 2, width: b - a};
        });
      }
      return best;
    }

    // Robots at a vertex stand beside it, on a ring just outside its circle,
    // centred in the widest gap between its edges: never on its number.
    beside(frame, robot, vertex) {
      const here = [];
      this.frames[frame].robots.forEach((r, i) => { if (r.vertex === vertex) here.push(i); });
      const distance = this.radius + this.marker + 2.5;
      const step = 2 * Math.asin(Math.min(1, (this.marker + 1) / distance));
      const gap = this.gaps[vertex];
      const angle = gap.middle + (here.indexOf(robot) - (here.length - 1) / 2) * step;
      return [distance * Math.cos(angle), distance * Math.sin(angle)];
    }

    // A robot on an edge is drawn at its middle, to the right of its way, so
    // that two robots crossing one edge in opposite directions pass side by side.
    sideways(edge, from, s, amount) {
      const ahead = this.pointOnEdge(edge, from, Math.min(1, s + 0.02));
      const behind = this.pointOnEdge(edge, from, Math.max(0, s - 0.02));
      const dx = ahead[0] - behind[0], dy = ahead[1] - behind[1], norm = Math.hypot(dx, dy) || 1;
      return [-dy / norm * amount, dx / norm * amount];
    }

    // Where robot i is drawn in frame f: {anchor, offset}.
    place(f, i) {
      const r = this.frames[f].robots[i];
      if (r.vertex !== undefined) return {anchor: this.centres[r.vertex], offset: this.beside(f, i, r.vertex)};
      return {anchor: this.pointOnEdge(r.edge, r.from, 0.5), offset: this.sideways(r.edge, r.from, 0.5, this.marker)};
    }

    // Where robot i is drawn a fraction a of the way from frame f to frame g,
    // the frame after it (f + 1, or a lasso's loop start).
    between(f, g, i, a) {
      const now = this.frames[f].robots[i], next = this.frames[g].robots[i];
      const p0 = this.place(f, i), p1 = this.place(g, i);
      const onEdge = r => r.vertex === undefined;
      // The edge it travels on, from which end, and how far along at 0 and at 1.
      let route = null;
      if (next.arrived) {
        route = {edge: next.arrived.edge, from: next.arrived.from, s0: onEdge(now) ? 0.5 : 0, s1: 1};
        if (onEdge(next)) route.bounce = true;  // arrived and bounced: to the far end and straight back
      } else if (onEdge(next) && !onEdge(now)) {
        route = {edge: next.edge, from: next.from, s0: 0, s1: 0.5};
      }
      const blend = (u, v) => [u[0] + (v[0] - u[0]) * a, u[1] + (v[1] - u[1]) * a];
      if (!route) {
        const base = blend(p0.anchor, p1.anchor), offset = blend(p0.offset, p1.offset);
        return [base[0] + offset[0], base[1] + offset[1]];
      }
      const s = route.bounce ? 0.5 + 0.5 * (1 - Math.abs(2 * a - 1)) : route.s0 + (route.s1 - route.s0) * a;
      const point = this.pointOnEdge(route.edge, route.from, s);
      // The way along the edge, then the ring around the vertex (or the side of the edge) it ends at.
      const ends = blend(p0.offset, p1.offset);
      const side = this.sideways(route.edge, route.from, s, this.marker * Math.sin(Math.PI * a));
      return [point[0] + ends[0] + side[0], point[1] + ends[1] + side[1]];
    }

    drawPorts() {
      const layer = this.svg.querySelector('g.ports');
      this.portLabels = [];
      this.animation.graph.ports.forEach((ports, v) => {
        this.portLabels[v] = ports.map((port, p) => {
          const distance = (this.radius + 11) / this.lengths[port.edge];
          const [x, y] = this.pointOnEdge(port.edge, v, Math.min(0.42, distance));
          const label = svgElement('text', {x: x.toFixed(1), y: y.toFixed(1), class: 'port',
                                            'data-vertex': v, 'data-port': p}, layer);
          label.textContent = p;
          return label;
        });
      });
    }

    drawRobots() {
      const layer = this.svg.querySelector('g.robots');
      this.robots = [];
      for (let i = 0; i < this.animation.robots; ++i) {
        const g = svgElement('g', {class: 'robot', 'data-robot': i}, layer);
        svgElement('circle', {r: this.marker.toFixed(1), fill: COLOURS[i % COLOURS.length]}, g);
        svgElement('text', {}, g).textContent = 'r' + i;
        this.robots.push(g);
      }
    }

    // Draws the robots a fraction a (0 <= a < 1) of the way from frame f to the next.
    render(f, a) {
      const next = this.successor(f);
      this.robots.forEach((g, i) => {
        let x, y;
        if (a > 0 && next !== f) {
          [x, y] = this.between(f, next, i, a);
        } else {
          const p = this.place(f, i);
          x = p.anchor[0] + p.offset[0];
          y = p.anchor[1] + p.offset[1];
        }
        g.setAttribute('transform', `translate(${x.toFixed(2)},${y.toFixed(2)})`);
      });
    }

    show(f) {
      const frame = this.frames[f];
      this.render(f, 0);
      frame.robots.forEach((r, i) => {
        const g = this.robots[i];
        if (r.vertex !== undefined) {
          g.dataset.vertex = r.vertex;
          delete g.dataset.edge;
          delete g.dataset.towards;
        } else {
          g.dataset.edge = r.edge;
          g.dataset.towards = r.to;
          delete g.dataset.vertex;
        }
        g.dataset.status = r.status;
      });
      const moved = new Set(frame.robots.filter(r => r.arrived).map(r => r.arrived.edge));
      this.paths.forEach((path, e) => path.classList.toggle('moved', moved.has(e)));
      frame.devices.forEach((device, v) => device.exits.forEach((exit, p) =>
        this.portLabels[v][p].classList.toggle('finished', exit.finished)));
    }

    // Returns the drawing as it is now, its presentation inlined, as an <svg>
    // element to place at x = left in an exported file.
    snapshot(left) {
      const copy = this.svg.cloneNode(true);
      const from = this.svg.querySelectorAll('*'), to = copy.querySelectorAll('*');
      from.forEach((element, n) => {
        const style = getComputedStyle(element);
        to[n].setAttribute('style', EXPORTED_STYLE.map(p => `${p}:${style.getPropertyValue(p)}`).join(';'));
        to[n].removeAttribute('class');
        to[n].removeAttribute('tabindex');
      });
      const [width, height] = [this.animation.layout.width, this.animation.layout.height];
      copy.setAttribute('x', left);
      copy.setAttribute('y', 26);
      copy.setAttribute('width', width);
      copy.setAttribute('height', height);
      copy.removeAttribute('class');
      copy.removeAttribute('role');
      return copy;
    }
  }

  class Player {
    constructor(animation, root) {
      this.animation = animation;
      this.root = root;
      const figures = root.querySelectorAll('figure.drawing');
      this.stages = [new Stage(animation, animation, figures[0])];
      if (animation.compare && figures[1]) this.stages.push(new Stage(animation, animation.compare, figures[1]));
      this.main = this.stages[0];
      this.frames = this.main.frames;
      this.count = Math.max(...this.stages.map(s => s.frames.length));
      this.slider = root.querySelector('.slider');
      this.label = root.querySelector('.frame-label');
      this.eventLine = root.querySelector('.event');
      this.banner = root.querySelector('.break-banner');
      this.loopBanner = root.querySelector('.loop-banner');
      this.device = root.querySelector('.device');
      this.playButton = root.querySelector('[data-action="play"]');
      this.speedSelect = root.querySelector('.speed select');
      this.speed = 1;
      for (const swatch of root.querySelectorAll('.legend i[data-robot]'))
        swatch.style.background = COLOURS[Number(swatch.dataset.robot) % COLOURS.length];
      // The slider and the timeline (one cell per frame: the claim's breaking
      // frame, a lasso's loop) come from the frames alone.
      this.slider.max = this.last();
      const strip = root.querySelector('.timeline');
      const loopFrom = this.main.loopFrom;
      this.timeline = [];
      for (let f = 0; f < this.count; ++f) {
        const cell = document.createElement('span');
        const frame = this.frames[Math.min(f, this.main.last())];
        cell.dataset.frame = f;
        cell.title = this.stages.map(s => s.frames[s.at(f)].label).join(' | ') + (frame.event ? ': ' + frame.event : '');
        if (f <= this.main.last() && frame.breaks.includes(animation.claim)) cell.classList.add('break');
        if (loopFrom !== null && f >= loopFrom) cell.classList.add('loop');
        if (loopFrom !== null && f === loopFrom) cell.classList.add('loop-start');
        strip.appendChild(cell);
        this.timeline.push(cell);
      }
      this.frame = 0;
      this.playing = false;
      this.selected = null;
      this.hovered = null;
      this.wire();
      this.show(0);
    }

    last() { return this.count - 1; }

    // The frame after f: the next one, or at the end of a lasso its loop's start.
    successor(f) {
      if (f < this.last()) return f + 1;
      return this.main.loopFrom === null ? f : this.main.loopFrom;
    }

    wire() {
      const action = {
        first: () => { this.pause(); this.show(0); },
        back: () => { this.pause(); this.show(Math.max(0, this.frame - 1)); },
        play: () => { this.playing ? this.pause() : this.play(); },
        step: () => { this.pause(); this.show(this.successor(this.frame)); },
        last: () => { this.pause(); this.show(this.last()); },
        export: () => this.download(),
      };
      this.action = action;
      for (const button of this.root.querySelectorAll('[data-action]'))
        button.addEventListener('click', action[button.dataset.action]);
      this.slider.addEventListener('input', () => { this.pause(); this.show(Number(this.slider.value)); });
      this.speedSelect.addEventListener('change', () => { this.speed = Number(this.speedSelect.value); });
      this.timeline.forEach((cell, f) => cell.addEventListener('click', () => { this.pause(); this.show(f); }));
      this.stages.forEach((stage, s) => {
        for (const vertex of stage.svg.querySelectorAll('g.vertex')) {
          const v = Number(vertex.dataset.vertex);
          vertex.addEventListener('click', () => {
            const same = this.selected && this.selected.stage === s && this.selected.vertex === v;
            this.selected = same ? null : {stage: s, vertex: v};
            this.showDevice();
          });
          vertex.addEventListener('mouseenter', () => { this.hovered = {stage: s, vertex: v}; this.showDevice(); });
          vertex.addEventListener('mouseleave', () => { this.hovered = null; this.showDevice(); });
        }
      });
      this.root.addEventListener('pointerdown', () => { active = this; });
      this.root.addEventListener('focusin', () => { active = this; });
      this.root.addEventListener('keydown', e => { if (this.key(e)) { e.preventDefault(); e.stopPropagation(); } });
    }

    // Arrow keys step, Home and End go to the ends, space plays or pauses.
    // Returns true iff the key was one of these.
    key(e) {
      const tag = e.target && e.target.tagName;
      if (tag === 'INPUT' || tag === 'SELECT' || (tag === 'BUTTON' && e.key === ' ')) return false;
      const keys = {ArrowRight: 'step', ArrowLeft: 'back', Home: 'first', End: 'last', ' ': 'play'};
      const name = keys[e.key];
      if (!name || e.altKey || e.ctrlKey || e.metaKey) return false;
      this.action[name]();
      return true;
    }

    show(f) {
      this.frame = f;
      this.stages.forEach(stage => stage.show(stage.at(f)));
      const frame = this.frames[this.main.at(f)];
      this.slider.value = f;
      this.label.textContent = `${frame.label} (frame ${f} of ${this.last()})`;
      this.eventLine.textContent = this.stages.length > 1
        ? this.stages.map(s => s.frames[s.at(f)].event).join('  |  ') : frame.event;
      const breaking = f <= this.main.last() && frame.breaks.includes(this.animation.claim);
      this.banner.hidden = !breaking;
      this.root.classList.toggle('breaking', breaking && !this.animation.witness);
      const looping = this.main.loopFrom !== null && f >= this.main.loopFrom;
      if (this.loopBanner) this.loopBanner.hidden = !looping;
      this.root.classList.toggle('looping', looping);
      this.timeline.forEach((cell, i) => cell.classList.toggle('current', i === f));
      this.showDevice();
    }

    showDevice() {
      const at = this.hovered || this.selected;
      this.stages.forEach((stage, s) => {
        for (const g of stage.svg.querySelectorAll('g.vertex'))
          g.classList.toggle('selected', !!this.selected && this.selected.stage === s &&
                                         Number(g.dataset.vertex) === this.selected.vertex);
      });
      if (!at) {
        this.device.innerHTML = '<p class="hint">Hover over or click a vertex to see its device.</p>';
        return;
      }
      const stage = this.stages[at.stage], v = at.vertex;
      const frame = stage.frames[stage.at(this.frame)];
      const device = frame.devices[v];
      const marks = this.animation.marks;
      const ports = this.animation.graph.ports[v];
      const portName = p => p === null ? '\u2014' : `port ${p} (to ${ports[p].to})`;
      const whose = this.stages.length > 1 ? ` (${text(at.stage === 0 ? this.animation.caption : this.animation.compare.caption)})` : '';
      let html = `<h4>Device at vertex ${v}${v === this.rootVertex() ? ' (root)' : ''}, ${text(frame.label)}${whose}</h4>`;
      html += '<table class="exits"><thead><tr><th>port</th><th>to</th><th>departures</th><th>finished</th>' +
              (marks.entered ? '<th>entered</th>' : '') + (marks.vertex_entrance ? '<th>entrance</th>' : '') +
              '</tr></thead><tbody>';
      device.exits.forEach((exit, p) => {
        html += `<tr data-port="${p}"><td>${p}</td><td>${ports[p].to}</td><td class="departures">${exit.departures}</td>` +
                `<td class="finished">${exit.finished ? 'finished' : '\u2014'}</td>` +
                (marks.entered ? `<td>${exit.entered ? 'yes' : '\u2014'}</td>` : '') +
                (marks.vertex_entrance ? `<td>${exit.vertex_entrance ? 'yes' : '\u2014'}</td>` : '') + '</tr>';
      });
      html += '</tbody></table><table class="robots-here"><thead><tr><th>robot</th><th>been here</th>' +
              '<th>original entrance</th><th>last left by</th></tr></thead><tbody>';
      device.robots.forEach((r, i) => {
        html += `<tr data-robot="${i}"><td>r${i}</td><td class="visited">${r.visited ? 'yes' : 'no'}</td>` +
                `<td>${r.visited ? (r.entrance === null ? 'none (root)' : portName(r.entrance)) : '\u2014'}</td>` +
                `<td>${portName(r.last_left)}</td></tr>`;
      });
      this.device.innerHTML = html + '</tbody></table>';
    }

    rootVertex() {
      const root = this.main.svg.querySelector('g.vertex.root');
      return root ? Number(root.dataset.vertex) : null;
    }

    render(f, a) {
      this.stages.forEach(stage => {
        // A stage that has reached its end stands still while the other plays on.
        stage.render(stage.at(f), f < stage.last() || stage.loopFrom !== null ? a : 0);
      });
    }

    play() {
      if (this.successor(this.frame) === this.frame) this.show(0);
      this.playing = true;
      this.playButton.textContent = '\u23f8 pause';
      let start = null;
      const tick = now => {
        if (!this.playing) return;
        if (start === null) start = now;
        const a = (now - start) * this.speed / STEP_MS;
        if (a >= 1) {
          const next = this.successor(this.frame);
          if (next === this.frame) { this.pause(); return; }
          this.show(next);
          start = now;
          if (this.successor(next) === next) { this.pause(); return; }
        } else {
          this.render(this.frame, a);
        }
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    }

    pause() {
      if (!this.playing) return;
      this.playing = false;
      this.playButton.textContent = '\u25b6 play';
      this.render(this.frame, 0);
    }

    // Returns the current frame as a standalone SVG file: every drawing of
    // the player as it is now, titled with the claim and the frame.
    exportSvg() {
      this.render(this.frame, 0);
      const gap = 16;
      const width = this.stages.reduce((w, s) => w + s.animation.layout.width, 0) + gap * (this.stages.length - 1);
      const height = this.animation.layout.height + 26;
      const out = svgElement('svg', {xmlns: SVG, width: width.toFixed(0), height: height.toFixed(0),
                                     viewBox: `0 0 ${width.toFixed(0)} ${height.toFixed(0)}`});
      svgElement('rect', {width: '100%', height: '100%', fill: '#ffffff'}, out);
      const title = svgElement('text', {x: 8, y: 17, style: 'font-family:sans-serif;font-size:13px;fill:#1b1b1b'}, out);
      const frame = this.frames[this.main.at(this.frame)];
      title.textContent = `${this.animation.claim} on ${this.animation.instance}, k = ${this.animation.robots}, ` +
                          `${this.animation.variant}: ${frame.label}`;
      let left = 0;
      for (const stage of this.stages) {
        out.appendChild(stage.snapshot(left));
        left += stage.animation.layout.width + gap;
      }
      return '<?xml version="1.0" encoding="UTF-8"?>\n' + new XMLSerializer().serializeToString(out) + '\n';
    }

    download() {
      const blob = new Blob([this.exportSvg()], {type: 'image/svg+xml'});
      const link = document.createElement('a');
      link.href = URL.createObjectURL(blob);
      link.download = `${this.animation.claim}-frame-${this.frame}.svg`;
      document.body.appendChild(link);
      link.click();
      link.remove();
      setTimeout(() => URL.revokeObjectURL(link.href), 10000);
    }
  }

  const data = JSON.parse(document.getElementById('mrdfs-data').textContent);
  const players = {};
  let active = null;
  for (const animation of data.animations) {
    const root = document.getElementById('cx-' + animation.claim);
    if (root) players[animation.claim] = new Player(animation, root);
  }
  // Keys typed outside every player step the one used last (or the first).
  document.addEventListener('keydown', e => {
    if (e.defaultPrevented || (e.target && e.target.closest && e.target.closest('.player'))) return;
    const player = active || Object.values(players)[0];
    if (player && player.key(e)) e.preventDefault();
  });
  window.mrdfs = {data, players, Player, Stage};
})();
