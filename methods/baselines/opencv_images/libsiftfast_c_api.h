// The C API of libsiftfast (zerofrog's fast re-implementation of Lowe's SIFT, 2008), as Debian 12 ships it in
// libotbsiftfast-8.1-1 (the library of the Orfeo Toolbox's copy, Utilities/otbsiftfast/siftfast.h). Its header
// is only in libotb-dev, which pulls in ITK, GDAL and Qt, so the declarations the library exports are repeated
// here. Images hold floats in [0, 1], row-major with `stride` floats per row; keypoints come as a linked list;
// descriptors are unit-length 128-vectors (Lowe's program writes them x 512, capped at 255). The library keeps
// global state (image and buffer pools): every call must be serialised.
#pragma once

extern "C" {

typedef struct ImageSt {
  int rows, cols;  // image size
  float* pixels;   // rows x stride floats
  int stride;      // floats from one row to the next (rows padded to 16 bytes)
}* SiftFastImage;

typedef struct KeypointSt {
  float row, col;      // sub-pixel position, pixels
  float scale, ori;    // scale (sigma, pixels) and orientation (radians, [-pi, pi])
  float descrip[128];  // the descriptor, unit length
  struct KeypointSt* next;
}* Keypoint;

Keypoint GetKeypoints(SiftFastImage image, unsigned int scales_per_octave);
SiftFastImage CreateImage(int rows, int cols);
void DestroyAllImages();
void DestroyAllResources();
void FreeKeypoints(Keypoint keypoints);

}  // extern "C"
