// Fragment shader: ${FRAGMENT_NOTE}
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;  // a sharp highlight (α = 1000) needs full float precision
#else
precision mediump float;
#endif
@if PER_VERTEX
varying vec3 v_Color;
@else
varying vec3 v_Position;
varying vec3 v_Normal;

${LIGHTING}
@endif

void main() {
@if PER_VERTEX
  vec3 colour = v_Color;
@else
  vec3 colour = shade(v_Position, v_Normal);
@endif
  // Clamped to [0, 1], no gamma: the slides' numbers are the pixels' numbers.
  gl_FragColor = vec4(clamp(colour, 0.0, 1.0), 1.0);
}
