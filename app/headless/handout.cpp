#include "headless/handout.hpp"

#include "headless/egl_context.hpp"
#include "image/png_file.hpp"
#include "io/atomic_file.hpp"
#include "labels/label_painter.hpp"
#include "labels/view_labels.hpp"
#include "render/comparison_renderer.hpp"
#include "render/mesh_library.hpp"
#include "render/offscreen_render.hpp"
#include "render/scene_renderer.hpp"
#include "render/surface_probe.hpp"
#include "render/teach_overlays.hpp"

#include "lightlab/exponent_match.hpp"
#include "lightlab/scene_json.hpp"
#include "lightlab/text_translations.hpp"
#include "lightlab/translation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

namespace lightlab {

namespace fs = std::filesystem;

namespace {

std::string escapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Notes as paragraphs: a blank line parts them, a line break stays one.
std::string notesHtml(const std::string& notes) {
  std::string html, paragraph;
  auto flush = [&] {
    if (!paragraph.empty()) {
      html += "<p>" + paragraph + "</p>\n";
      paragraph.clear();
    }
  };
  std::size_t start = 0;
  while (start <= notes.size()) {
    const std::size_t end = std::min(notes.find('\n', start), notes.size());
    const std::string line = notes.substr(start, end - start);
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      flush();
    } else {
      paragraph += (paragraph.empty() ? "" : "<br>\n") + escapeHtml(line);
    }
    start = end + 1;
  }
  flush();
  return html;
}

RenderOptions optionsFor(const LessonTools& tools, bool lightMarkers) {
  RenderOptions o;
  o.normalMode = tools.normalMatrix;
  switch (tools.terms) {
    case LessonTerms::All: o.terms = TermView::All; break;
    case LessonTerms::Ambient: o.terms = TermView::Ambient; break;
    case LessonTerms::Diffuse: o.terms = TermView::Diffuse; break;
    case LessonTerms::Specular: o.terms = TermView::Specular; break;
    case LessonTerms::Attenuation: o.terms = TermView::Attenuation; break;
  }
  o.termLight = tools.termLight;
  o.drawLightMarkers = lightMarkers;
  return o;
}

// The split view's sides as the viewer draws them: the scene's objects keep
// their α on the Phong side; the Blinn-Phong side has e'(α) when matched.
Scene withModel(Scene scene, LightingModel model, bool matched) {
  const bool wasBlinn = scene.lighting.model == LightingModel::BlinnPhong;
  scene.lighting.model = model;
  if (model == LightingModel::BlinnPhong && matched && !wasBlinn) {
    for (SceneObject& o : scene.objects) {
      o.material.shininess = static_cast<float>(matchedBlinnPhongExponent(o.material.shininess));
    }
  }
  return scene;
}

Scene withShading(Scene scene, ShadingMode shading) {
  scene.lighting.shading = shading;
  return scene;
}

// What the viewer writes over the step's view (teach_panels' viewLabelsFor
// for the state a lesson sets: exponents with several objects, the split's
// captions), its words in the current language (the formulas stay).
std::vector<ViewLabel> stepLabels(const LessonStep& step, const std::optional<ProbeReading>& probe,
                                  const Camera& camera, Viewport viewport, float textHeight) {
  const Scene& scene = step.scene;
  std::vector<ViewLabel> labels;
  if (scene.objects.size() > 1 && step.tools.split == LessonSplit::Off && !step.tools.difference) {
    labels = exponentLabels(scene, camera, viewport);
  }
  if (probe) {
    const auto more = probeLabels(*probe, static_cast<std::size_t>(step.tools.probeLight),
                                  probeArrowLength(*probe, camera.fovyDeg), camera, viewport, textHeight);
    labels.insert(labels.end(), more.begin(), more.end());
  }
  if (step.tools.split != LessonSplit::Off) {
    char left[64], right[64];
    if (step.tools.split == LessonSplit::Models) {
      const double alpha = scene.objects.front().material.shininess;
      std::snprintf(left, sizeof left, "Phong  α = %.4g", alpha);
      const double e = step.tools.matched ? matchedBlinnPhongExponent(alpha) : alpha;
      std::snprintf(right, sizeof right,
                    step.tools.matched ? i18n::tr("Blinn-Phong  e = %.4g (matched)") : "Blinn-Phong  e = %.4g", e);
    } else {
      std::snprintf(left, sizeof left, "%s", i18n::tr("Per vertex (Gouraud)"));
      std::snprintf(right, sizeof right, "%s", i18n::tr("Per fragment (Phong shading)"));
    }
    const auto captions = splitCaptions(left, right, step.tools.divider, viewport, textHeight);
    labels.insert(labels.end(), captions.begin(), captions.end());
  }
  return labels;
}

class StepPainter {
 public:
  static std::unique_ptr<StepPainter> create(bool verbose, std::string* error) {
    std::unique_ptr<StepPainter> p(new StepPainter());
    p->m_context = HeadlessContext::create(error);
    if (!p->m_context) {
      return nullptr;
    }
    if (verbose) {
      std::cerr << "lightlab render: " << p->m_context->description() << "\n";
    }
    std::string shaderError;
    p->m_renderer = SceneRenderer::create(ShaderFileSource::fromEnvironment(), &shaderError);
    if (!p->m_renderer) {
      *error = "shaders failed to build:\n" + shaderError;
      return nullptr;
    }
    auto painter = LabelPainter::load(labelFontPath(), error);
    if (!painter) {
      return nullptr;
    }
    p->m_labels = std::make_unique<LabelPainter>(std::move(*painter));
    if (p->m_labels->lacksGlyphs(i18n::currentLanguageText())) {
      // Chinese captions: the characters DejaVu lacks from Noto Sans CJK.
      const LabelFallbackFont& fallback = labelFallbackFont();
      std::string why;
      if (!p->m_labels->addFallback(fallback.file, fallback.index, &why)) {
        std::cerr << "lightlab render: " << why << " (the labels' characters it has are drawn as boxes)\n";
      }
    }
    p->m_overlay = OverlayRenderer::create(ShaderFileSource::fromEnvironment(), error);
    if (!p->m_overlay) {
      return nullptr;
    }
    p->m_overlays = std::make_unique<TeachOverlays>(*p->m_overlay);
    return p;
  }

  std::optional<RgbaImage> draw(const LessonStep& step, const fs::path& base, int width, int height, bool markers,
                                std::string* error) {
    const Scene& scene = step.scene;
    const RenderOptions options = optionsFor(step.tools, markers);
    RenderReport report;
    std::string problem;
    // The probe where the step puts it: the nearest point of the object's mesh.
    std::optional<ProbeReading> probe;
    const Viewport full{width, height};
    const Camera fullCamera = effectiveCamera(scene, m_meshes, base, full.aspect());
    if (step.tools.probe && step.tools.probePoint) {
      SurfaceAnchor wanted;
      wanted.object = step.tools.probePoint->object;
      wanted.partPosition = step.tools.probePoint->point;
      if (const auto anchor = followSurface(scene, m_meshes, base, wanted)) {
        probe = readProbe(scene, m_meshes, base, fullCamera, *anchor, options);
      }
    }
    const auto drawn = drawOffscreen(
        width, height,
        [&](Viewport vp) {
          const Camera camera = effectiveCamera(scene, m_meshes, base, vp.aspect());
          if (step.tools.difference) {
            if (!m_difference) {
              m_difference = DifferenceRenderer::create(ShaderFileSource::fromEnvironment(), &problem);
            }
            if (m_difference) {
              report = m_difference->draw(*m_renderer, withModel(scene, LightingModel::Phong, false),
                                          withModel(scene, LightingModel::BlinnPhong, step.tools.matched), camera,
                                          m_meshes, base, vp, options, 4.0f);
            }
          } else if (step.tools.split == LessonSplit::Models) {
            report = drawSplit(*m_renderer, withModel(scene, LightingModel::Phong, false),
                               withModel(scene, LightingModel::BlinnPhong, step.tools.matched), camera, m_meshes, base,
                               vp, options, splitX(step, vp));
          } else if (step.tools.split == LessonSplit::Shading) {
            report = drawSplit(*m_renderer, withShading(scene, ShadingMode::Vertex),
                               withShading(scene, ShadingMode::Fragment), camera, m_meshes, base, vp, options,
                               splitX(step, vp));
          } else {
            report = m_renderer->draw(scene, camera, m_meshes, base, vp, options);
          }
          if (step.tools.normals && (step.tools.vertexNormals || step.tools.faceNormals)) {
            m_overlays->drawNormals(scene, step.tools.normalMatrix, step.tools.vertexNormals, step.tools.faceNormals,
                                    camera, vp, m_meshes, base);
          }
          if (probe) {
            m_overlays->drawProbe(*probe, static_cast<std::size_t>(step.tools.probeLight), camera, vp);
          }
        },
        error);
    if (!drawn || !problem.empty() || !report.problems.empty()) {
      for (const std::string& p : report.problems) {
        problem += (problem.empty() ? "" : "; ") + p;
      }
      if (error->empty()) {
        *error = problem;
      }
      return std::nullopt;
    }
    RgbaImage image = *drawn;
    const float textHeight = defaultLabelHeight(height);
    m_labels->paint(image, stepLabels(step, probe, fullCamera, full, textHeight), textHeight);
    if (step.tools.split != LessonSplit::Off) {
      // 2 pixels at the viewer's 720-pixel view, in proportion here.
      paintDivider(image, step.tools.divider * static_cast<float>(width), 2.0f * static_cast<float>(height) / 720.0f,
                   0xC8FFFFFFu);
    }
    return image;
  }

 private:
  StepPainter() = default;
  static int splitX(const LessonStep& step, Viewport vp) {
    return static_cast<int>(std::lround(step.tools.divider * static_cast<float>(vp.width)));
  }

  std::unique_ptr<HeadlessContext> m_context;
  std::unique_ptr<SceneRenderer> m_renderer;
  std::unique_ptr<DifferenceRenderer> m_difference;
  std::unique_ptr<LabelPainter> m_labels;
  std::unique_ptr<OverlayRenderer> m_overlay;
  std::unique_ptr<TeachOverlays> m_overlays;
  MeshLibrary m_meshes;
};

}  // namespace

std::string handoutLanguageTag(std::string_view code) {
  if (code == "pseudo") {
    return "en-XA";  // the pseudo-locale's conventional tag: English, made longer
  }
  std::string tag(code);
  std::replace(tag.begin(), tag.end(), '_', '-');  // zh_CN (gettext) is zh-CN (BCP 47)
  return tag;
}

std::string handoutHtml(const Lesson& lesson, const std::vector<std::string>& images, int width, int height) {
  const std::string title = escapeHtml(lesson.title.empty() ? std::string(i18n::tr("Lesson"))
                                                            : shownText(lesson.title, lesson.titleTranslations));
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"" + handoutLanguageTag(i18n::currentLanguage()) +
      "\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + title +
      "</title>\n"
      "<style>\n"
      "body { font-family: 'DejaVu Sans', Helvetica, Arial, sans-serif; max-width: 60em; margin: 2em auto;"
      " padding: 0 1em; color: #111; line-height: 1.4; }\n"
      "h1 { font-size: 1.8em; }\n"
      "section { margin: 2em 0; break-inside: avoid; page-break-inside: avoid; }\n"
      "h2 { font-size: 1.25em; margin-bottom: 0.4em; }\n"
      "img { width: 100%; height: auto; border: 1px solid #ccc; }\n"
      "footer { color: #666; font-size: 0.85em; }\n"
      "@media print { body { margin: 0; max-width: none; } section { margin: 1.2em 0; } }\n"
      "</style>\n</head>\n<body>\n<h1>" +
      title + "</h1>\n";
  for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
    const LessonStep& s = lesson.steps[i];
    const std::string stepTitle = escapeHtml(shownText(s.title, s.titleTranslations));
    html += "<section>\n<h2>" + std::to_string(i + 1) + ". " + stepTitle + "</h2>\n<img src=\"" +
            escapeHtml(images[i]) + "\" width=\"" + std::to_string(width) + "\" height=\"" + std::to_string(height) +
            "\" alt=\"" + stepTitle + "\">\n" + notesHtml(shownText(s.notes, s.notesTranslations)) + "</section>\n";
  }
  html += "<footer>" +
          escapeHtml(i18n::tr("Made with LightLab; each image carries its scene: open it in LightLab to explore it.")) +
          "</footer>\n</body>\n</html>\n";
  return html;
}

int writeHandout(const HandoutRequest& request) {
  const Lesson& lesson = request.lesson;
  std::error_code ec;
  if (!fs::is_directory(request.output, ec)) {
    if (!fs::create_directory(request.output, ec) || ec) {
      std::cerr << "lightlab render: cannot create the handout folder '" << request.output.string()
                << "': " << (ec ? ec.message() : "it exists and is not a folder") << "\n";
      return 1;
    }
  }
  std::string error;
  auto painter = StepPainter::create(request.verbose, &error);
  if (!painter) {
    std::cerr << "lightlab render: " << error << "\n";
    return 1;
  }
  // Every image first: a step that cannot be drawn writes nothing at all.
  std::vector<RgbaImage> images;
  std::vector<std::string> names;
  int failures = 0;
  for (std::size_t i = 0; i < lesson.steps.size(); ++i) {
    const LessonStep& step = lesson.steps[i];
    names.push_back(stepSlug(i, lesson.steps.size(), step.title) + ".png");
    error.clear();
    auto image = painter->draw(step, request.sceneFolder, request.width, request.height, request.lightMarkers, &error);
    if (!image) {
      std::cerr << request.source << ": steps[" << i << "] (" << step.title << "): " << error << "\n";
      ++failures;
      continue;
    }
    images.push_back(std::move(*image));
  }
  if (failures > 0) {
    return 1;
  }
  std::vector<fs::path> written;
  auto undo = [&] {
    for (const fs::path& p : written) {
      fs::remove(p, ec);
    }
  };
  for (std::size_t i = 0; i < images.size(); ++i) {
    const fs::path path = request.output / names[i];
    if (auto problem = writePngAtomically(path, images[i], sceneToJson(lesson.steps[i].scene))) {
      std::cerr << *problem << "\n";
      undo();
      return 1;
    }
    written.push_back(path);
  }
  const std::string html = handoutHtml(lesson, names, request.width, request.height);
  const fs::path page = request.output / "index.html";
  if (auto problem = writeFileAtomically(page, [&](std::FILE* out) -> std::optional<std::string> {
        if (std::fwrite(html.data(), 1, html.size(), out) != html.size()) {
          return "cannot write";
        }
        return std::nullopt;
      })) {
    std::cerr << *problem << "\n";
    undo();
    return 1;
  }
  for (const fs::path& p : written) {
    std::cout << p.string() << "\n";
  }
  std::cout << page.string() << "\n";
  return 0;
}

}  // namespace lightlab
