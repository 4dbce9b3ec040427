out vec4 o_Color;

void main() { o_Color = vec4(0.8, 0.8, 0.8, 1.0); }
