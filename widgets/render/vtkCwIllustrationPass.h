/**
 * @class vtkCwIllustrationPass
 * @brief Illustrative image-space effects of Li et al. 2007 (sections 4.4 and 5.4) as one
 * render pass over the normal scene: edge shadows, edge shading of cut surfaces, and real-time
 * depth cueing (silhouette and crease lines, dimming and desaturation with distance).
 *
 * The delegate (usually a vtkRenderStepsPass) draws the scene into a G-buffer in one geometry
 * pass: colour, a per-pixel normal buffer with a cut-surface flag (written by the polydata
 * mappers through this pass's shader replacements, as vtkSSAOPass does in 9.1) and a depth
 * texture. Image-space passes follow, each only inside the union of the visible props' screen
 * rectangles (widened by the search radius; the intermediate images are cleared to "nothing
 * here" first):
 *  1. features, only where the scene drew (early depth test): near-side depth-discontinuity
 *     pixels (with their depth and the local depth slope), crease pixels of the normal buffer,
 *     crease pixels of cut surfaces;
 *  (pack: what the searches need of four pixels of a row in one texel; tiles: per 8x8 tile,
 *  the least depth of its discontinuity pixels and whether it holds a cut crease, dilated by
 *  two tiles, so that the searches skip the tiles without edges and the pixels that nothing
 *  around can occlude;)
 *  2. rows: per pixel, along its row within the shadow / shading radius, the nearest
 *     discontinuity, the discontinuity nearest the viewer and the nearest cut-surface crease
 *     (one packed texel);
 *  3. composite: the same along the column, which gives the nearest feature in the disc
 *     (a separable search: 2 (2R + 1) reads instead of (2R + 1)^2, a quarter of them in the
 *     rows); then edge shadows (gamma = s ((D_img - d_img) / D_img)^t, cw::EdgeShadowGamma),
 *     edge shading, lines and fading, written to the renderer's framebuffer with the scene's
 *     depth.
 * Every skip is exact: the pictures are those of the full-image passes.
 * Overlay props (labels) are drawn afterwards, untouched by the effects.
 *
 * Target emphasis and the flat colouring of cut surfaces are properties of the actors (see
 * cw::AddIllustrationActors); an actor drawing cut surfaces carries CUT_SURFACE() = 1 in its
 * property keys, an actor drawing a target TARGET() = 1.
 *
 * The model size (for D_depth) and the depth range used for fading are taken from the
 * renderer's visible prop bounds every frame, so the pass needs no set-up beyond its style.
 */
#ifndef vtkCwIllustrationPass_h
#define vtkCwIllustrationPass_h

#include "cwIllustrationStyle.h"
#include "cwrender_export.h"

#include <vtkImageProcessingPass.h>

#include <map>

class vtkInformationIntegerKey;
class vtkOpenGLFXAAFilter;
class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkTextureObject;

class CWRENDER_EXPORT vtkCwIllustrationPass : public vtkImageProcessingPass
{
public:
  static vtkCwIllustrationPass* New();
  vtkTypeMacro(vtkCwIllustrationPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The effects and their parameters (see cwIllustrationStyle.h for units, defaults and
   * ranges). Emphasis and labels are ignored here: they belong to the scene.
   */
  void SetStyle(const cw::IllustrationStyle& style);
  const cw::IllustrationStyle& GetStyle() const { return this->Style; }
  ///@}

  ///@{
  /**
   * The model size that D_depth is a fraction of; 0 (the default) = the mean bounding-box
   * dimension of the renderer's visible props, measured every frame. Model units, >= 0.
   */
  vtkSetClampMacro(ModelSize, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ModelSize, double);
  ///@}

  ///@{
  /**
   * The model's feature scale (cw::ModelFeatureScale): within one part, depth jumps and
   * creases below Style.FeatureScale's multiples of it draw no lines and no edge shadows (the
   * stair steps of segmentation-derived surfaces). Model units, >= 0; 0 (the default) = every
   * discontinuity counts, as before issue 18.
   */
  vtkSetClampMacro(FeatureScale, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(FeatureScale, double);
  ///@}

  /**
   * Integer key of an actor's property keys: 1 when the actor draws cut surfaces.
   */
  static vtkInformationIntegerKey* CUT_SURFACE();

  /**
   * Integer key of an actor's property keys: 1 when the actor draws a target (issue 18):
   * depth cueing's fade leaves it alone unless the style's Emphasis.TargetsFade. Written with
   * the cut-surface flag into the normal buffer's third channel: 0 plain, 0.25 target, 0.75
   * cut surface, 1 cut surface of a target (a cut surface is > 0.5, as before).
   */
  static vtkInformationIntegerKey* TARGET();

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;

protected:
  vtkCwIllustrationPass();
  ~vtkCwIllustrationPass() override;

  void InitializeGraphicsResources(vtkOpenGLRenderWindow* renWin, int w, int h);
  void RenderGBuffer(const vtkRenderState* s, int w, int h);
  /// Rect: the union of the visible props' screen rectangles, widened by the search radius,
  /// clamped to the w x h image; the whole image when a corner is behind the camera.
  void ComputeScreenRect(vtkRenderer* r, int w, int h);
  bool RenderQuad(vtkOpenGLRenderWindow* renWin, vtkOpenGLQuadHelper*& helper, int kind);
  /// The search radius in pixels: the larger enabled image radius, rounded up (<= 16).
  int SearchRadius() const;

  cw::IllustrationStyle Style;
  double ModelSize = 0.0;
  double FeatureScale = 0.0;

  vtkOpenGLFramebufferObject* GBuffer = nullptr;    // scene: colour, normals, depth
  vtkOpenGLFramebufferObject* PostBuffer = nullptr; // features and rows
  vtkOpenGLFramebufferObject* TileBuffer = nullptr; // 8x8 tiles holding edges
  vtkTextureObject* ColorTexture = nullptr;
  vtkTextureObject* NormalTexture = nullptr;
  vtkTextureObject* DepthTexture = nullptr;
  vtkTextureObject* DepthCopy = nullptr; // the depth test of the feature pass
  vtkTextureObject* FeatureTexture = nullptr;
  vtkTextureObject* RowTexture = nullptr;
  vtkTextureObject* PackedTexture = nullptr; // four pixels a texel, for the searches
  vtkTextureObject* TileTexture = nullptr;
  vtkTextureObject* DilatedTileTexture = nullptr;
  vtkOpenGLQuadHelper* FeatureQuad = nullptr;
  vtkOpenGLQuadHelper* PackQuad = nullptr;
  vtkOpenGLQuadHelper* RowQuad = nullptr;
  int RowQuadRadius = -1; // the radius RowQuad's shader was unrolled for
  vtkOpenGLQuadHelper* TileQuad = nullptr;
  vtkOpenGLQuadHelper* DilateQuad = nullptr;
  vtkOpenGLQuadHelper* CompositeQuad = nullptr;
  int QuadCuts = -1;   // 1: the feature and composite shaders handle cut surfaces
  int QuadScaled = -1; // 1: the feature shader applies the feature scale

  // Per-frame values handed to the quads.
  double Near = 0, Far = 1, DepthMin = 0, DepthMax = 1, FrameModelSize = 1;
  int Parallel = 0;
  int Rect[4] = { 0, 0, 0, 0 }; // x0, y0, x1, y1 (exclusive) in the intermediate images
  int CopyBackground = 0;
  double Background[3] = { 1, 1, 1 };
  double PixelWorld[2] = { 0, 0 }; // a pixel's size at linear depth z: [0] + [1] z, model units
  // Per visible prop, the part tag written to the normal buffer's alpha (1..255, / 255): the
  // feature pass keeps the tests without scale across a change of tag (a part boundary).
  std::map<vtkProp*, int> PartTags;
  vtkOpenGLFXAAFilter* FXAA = nullptr; // Style.Antialias

private:
  vtkCwIllustrationPass(const vtkCwIllustrationPass&) = delete;
  void operator=(const vtkCwIllustrationPass&) = delete;
};

#endif
